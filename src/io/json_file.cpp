// Reading a JSON file, comparing two documents (see json_file.hpp).
#include "io/json_file.hpp"

#include <cmath>
#include <fstream>
#include <set>

#include "dem/errors.hpp"

namespace repose {

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot be read (no such file?)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not valid JSON (" + std::string(e.what()) + ")");
  }
}

double json_number_at(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* at = &j;
  for (const char* k : path) {
    if (!at->is_object() || !at->contains(k)) return NAN;
    at = &(*at)[k];
  }
  return at->is_number() ? at->get<double>() : NAN;
}

namespace {

// A value as JSON text a message can quote: a whole table or list is shortened, not dumped.
std::string value_text(const nlohmann::json* j) {
  if (j == nullptr) return "absent";
  std::string text = j->dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

// Descends into the first difference of two unequal values: into a key of two objects (keys
// in sorted order), into an element of two lists of one length when that element is itself a
// table or list; elsewhere the difference is the values themselves.
void locate(const nlohmann::json& first, const nlohmann::json& second, JsonDifference& d) {
  if (first.is_object() && second.is_object()) {
    std::set<std::string> keys;
    for (const auto& [k, v] : first.items()) keys.insert(k);
    for (const auto& [k, v] : second.items()) keys.insert(k);
    for (const std::string& k : keys) {
      const bool in_first = first.contains(k), in_second = second.contains(k);
      if (in_first && in_second && first.at(k) == second.at(k)) continue;
      d.key += (d.key.empty() ? "" : ".") + k;
      if (in_first && in_second) return locate(first.at(k), second.at(k), d);
      d.first = value_text(in_first ? &first.at(k) : nullptr);
      d.second = value_text(in_second ? &second.at(k) : nullptr);
      return;
    }
  }
  if (first.is_array() && second.is_array() && first.size() == second.size())
    for (std::size_t i = 0; i < first.size(); ++i) {
      if (first[i] == second[i]) continue;
      if (!first[i].is_structured() || !second[i].is_structured()) break;
      d.key.append("[").append(std::to_string(i)).append("]");
      return locate(first[i], second[i], d);
    }
  d.first = value_text(&first);
  d.second = value_text(&second);
}

}  // namespace

JsonDifference first_json_difference(const nlohmann::json& first, const nlohmann::json& second) {
  JsonDifference d;
  if (first == second) return d;
  d.differ = true;
  locate(first, second, d);
  return d;
}

}  // namespace repose
