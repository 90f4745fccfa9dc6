#pragma once
// Random byte edits of a valid file, for the readers' "never anything but a result or an
// InputError" tests: one to four overwrites, deletions or insertions of a syntax character.

#include <random>
#include <string>
#include <string_view>

namespace mensura::test {

// text: in, the valid file. random: in and out. insertable: in, the characters insertions
// draw from (a string_view may hold a NUL). whenEmpty: in, what an edit that emptied the text
// leaves. Returns the edited text.
inline std::string randomlyEdited(std::string text, std::mt19937& random,
                                  std::string_view insertable, char whenEmpty) {
  const int edits = 1 + static_cast<int>(random() % 4);
  for (int e = 0; e < edits; ++e) {
    const std::size_t at = random() % text.size();
    switch (random() % 3) {
    case 0:
      text[at] = static_cast<char>(random() % 256);
      break;
    case 1:
      text.erase(at, 1 + random() % 8);
      break;
    default:
      text.insert(at, 1, insertable[random() % insertable.size()]);
    }
    if (text.empty()) text.push_back(whenEmpty);
  }
  return text;
}

} // namespace mensura::test
