#pragma once
// Splitting one CSV line as io::csv_field writes it: fields quoted when they hold commas,
// quotes or newlines, a quote inside doubled. Plan and result files are read back with it.

#include <string>
#include <string_view>
#include <vector>

namespace obs_track::sweep {

std::vector<std::string> split_csv_line(std::string_view line);

// Appends ",FIELD" (FIELD as given: quote it first with io::csv_field where it needs it).
// Also sidesteps GCC 12's false -Wrestrict warning on `"," + std::string`.
inline void append_field(std::string& line, std::string_view field) {
  line += ',';
  line.append(field);
}

// The lines of a text without their '\n' (a last line without one counts too).
std::vector<std::string_view> text_lines(std::string_view text);

}  // namespace obs_track::sweep
