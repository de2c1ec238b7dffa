// The origins of a scenario's keys, and input errors blamed on them.
#include "io/key_origins.hpp"

#include <algorithm>
#include <sstream>

namespace repose {
namespace {

// "pairs.a-b.key" -> "pairs.b-a.key"; other keys unchanged.
std::string swap_pair(const std::string& key) {
  const auto parts = split_dots(key);
  if (parts.size() < 2 || parts[0] != "pairs") return key;
  const auto dash = parts[1].find('-');
  if (dash == std::string::npos) return key;
  std::string k = "pairs." + parts[1].substr(dash + 1) + "-" + parts[1].substr(0, dash);
  for (std::size_t i = 2; i < parts.size(); ++i) k += "." + parts[i];
  return k;
}

}  // namespace

std::vector<std::string> split_dots(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  std::string part;
  while (std::getline(ss, part, '.')) parts.push_back(part);
  return parts;
}

void KeyOrigins::record_file(const toml::table& t, const std::string& prefix) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix + std::string(k.str());
    origin_[key] = source_;
    if (const toml::table* sub = v.as_table()) record_file(*sub, key + ".");
  }
}

void KeyOrigins::record_set(const std::vector<std::string>& path, const std::string& assignment) {
  std::string key;
  for (std::size_t k = 0; k < path.size(); ++k) {
    key += (k ? "." : "") + path[k];
    if (k + 1 == path.size() || !origin_.count(key))
      origin_[key] = "command line (--set " + assignment + ")";
  }
}

std::string KeyOrigins::attribute(const std::string& msg) const {
  std::vector<std::string> found;
  // A suggested name ("did you mean 'protocol'?") is not where the value came from.
  const std::string blamed = msg.substr(0, msg.find(" (did you mean "));
  for (auto open = blamed.find('\''); open != std::string::npos;) {
    const auto close = blamed.find('\'', open + 1);
    if (close == std::string::npos) break;
    const std::string o = of(blamed.substr(open + 1, close - open - 1));
    if (!o.empty() && std::find(found.begin(), found.end(), o) == found.end()) found.push_back(o);
    open = blamed.find('\'', close + 1);
  }
  if (found.empty()) return source_ + ": " + msg;
  std::string who;
  for (const auto& o : found) who += (who.empty() ? "" : " and ") + o;
  return who + ": " + msg;
}

std::string KeyOrigins::of(const std::string& key) const {
  for (std::string k = key; !k.empty();) {
    if (auto it = origin_.find(k); it != origin_.end()) return it->second;
    if (auto it = origin_.find(swap_pair(k)); it != origin_.end()) return it->second;
    const auto dot = k.rfind('.');
    k = dot == std::string::npos ? "" : k.substr(0, dot);
  }
  return "";
}

}  // namespace repose
