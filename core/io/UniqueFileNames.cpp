#include "core/io/UniqueFileNames.h"

#include <cctype>

namespace mensura {
namespace {

std::string lowerCase(std::string s) {
  for (char& c : s)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

} // namespace

std::string UniqueFileNames::add(std::string_view id, bool* suffixed) {
  std::string name;
  for (const char c : id) {
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '-' || c == '_' || c == '.';
    name += safe ? c : '_';
  }
  if (name.empty() || name.front() == '.') name.insert(name.begin(), '_');
  if (name.size() > 100) name.resize(100);
  std::string unique = name;
  for (int n = 2; taken_.count(lowerCase(unique)); ++n)
    unique = name + "-" + std::to_string(n);
  taken_.insert(lowerCase(unique));
  if (suffixed) *suffixed = unique != name;
  return unique;
}

} // namespace mensura
