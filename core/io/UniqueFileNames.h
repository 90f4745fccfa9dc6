#pragma once
// File names made from ids that come from input (subject ids of a set, a CSV's subjectid
// column): safe in any folder and never two alike, so that no written file replaces another.

#include <set>
#include <string>
#include <string_view>

namespace mensura {

class UniqueFileNames {
public:
  // id: in, any text. Returns a name of [A-Za-z0-9._-] (every other byte becomes '_'), at most
  // 100 bytes, never empty, hidden (leading '.'), "." or ".."; a name already given out, in any
  // letter case (case-insensitive file systems), gets "-2", "-3", ... appended.
  // suffixed: out, optional: whether it had to.
  std::string add(std::string_view id, bool* suffixed = nullptr);

private:
  std::set<std::string> taken_; // lower case
};

} // namespace mensura
