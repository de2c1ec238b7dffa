// Where each key of a scenario came from: the file (or preset) for what it holds, the --set
// that last gave it for an override. Input errors are prefixed with the origins of the keys
// they quote, so an error is blamed on the value that caused it.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace repose {

// "a.b.c" -> {"a", "b", "c"}.
std::vector<std::string> split_dots(const std::string& key);

class KeyOrigins {
 public:
  explicit KeyOrigins(std::string source) : source_(std::move(source)) {}

  // Every key of the file's table (recursively) came from the source.
  void record_file(const toml::table& t, const std::string& prefix = "");
  // path: the key as applied (a pair in the file's order); existing parents keep theirs.
  void record_set(const std::vector<std::string>& path, const std::string& assignment);
  // "ORIGIN: msg" for the origins of the keys the message quotes ('a.b'), in order; the
  // source when it quotes none that anybody gave.
  std::string attribute(const std::string& msg) const;

 private:
  std::string source_;
  std::map<std::string, std::string> origin_;

  // The key's origin, or its nearest given table's (a required key missing from a table);
  // "" for a default. A pair may be named in either order.
  std::string of(const std::string& key) const;
};

}  // namespace repose
