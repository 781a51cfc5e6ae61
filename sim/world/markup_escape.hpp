// Text for XML (the generated MJCF) and HTML (the sweep report): the five characters with a
// meaning in markup become entities, so any text is safe inside an element or a quoted
// attribute.
#pragma once

#include <string>

namespace sim {

inline std::string escapeMarkup(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace sim
