// File paths in JSON files (presets, manifests). JSON text is UTF-8, but a path is whatever
// bytes the OS accepts: a path that is valid UTF-8 is stored as a plain string, any other as
// {"bytes": "<hex of every byte>", "text": "<the same with U+FFFD for bad bytes>"}, so every
// path round-trips exactly and the file stays valid JSON (nlohmann refuses to write invalid
// UTF-8). Readers accept both forms. Templates: for nlohmann::json and ordered_json alike.
#pragma once
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace eyetooth {

// True when `s` is well-formed UTF-8 (no overlong forms, surrogates or code points > U+10FFFF).
bool isValidUtf8(const std::string& s);
// `s` with every ill-formed sequence replaced by U+FFFD: for messages and display text.
std::string utf8Lossy(const std::string& s);
std::string hexBytes(const std::string& s);
// Decodes hexBytes(); false on odd length or a non-hex digit.
bool bytesFromHex(const std::string& hex, std::string& out);

template <class Json>
Json jsonFromPath(const std::string& path) {
  if (isValidUtf8(path)) return Json(path);
  Json j = Json::object();
  j["bytes"] = hexBytes(path);
  j["text"] = utf8Lossy(path);
  return j;
}

template <class Json>
Json jsonFromPaths(const std::vector<std::string>& paths) {
  Json a = Json::array();
  for (const std::string& p : paths) a.push_back(jsonFromPath<Json>(p));
  return a;
}

// The path `j` holds (either form); false when `j` is neither.
template <class Json>
bool pathFromJson(const Json& j, std::string& out) {
  if (j.is_string()) {
    out = j.template get<std::string>();
    return true;
  }
  if (j.is_object() && j.contains("bytes") && j["bytes"].is_string())
    return bytesFromHex(j["bytes"].template get<std::string>(), out);
  return false;
}

}  // namespace eyetooth
