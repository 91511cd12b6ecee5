#pragma once
/// \file xml_text.h
/// Text placed into the XML files the tools write (the snapshots' XDMF, the fields' .pvd).
#include <string>

namespace gw {

/// `text` with the XML special characters &, <, >, " escaped, fit for an attribute value or element text
/// (XML 1.0, section 2.4; ' is left, the files quote attributes with ").
inline std::string xml_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

}  // namespace gw
