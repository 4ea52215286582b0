#pragma once
// printf's "%.12g" of a double, byte for byte, without printf: the format of every number in
// the project's CSV files (io/results_csv.hpp). A timeseries row is some 50 numbers, and
// formatting them was a tenth of a whole unicycle run (docs/results/performance.md).

namespace obs_track::io {

// The room format_general12 needs at out: its longest text is 19 bytes ("-1.23456789012e-308"),
// and it copies digits in fixed 16-byte blocks, which may write past the end of the text.
inline constexpr int kGeneral12BufferChars = 40;

// Writes "%.12g" of value at out (kGeneral12BufferChars bytes, no terminating zero) and returns
// the end of the text.
char* format_general12(char* out, double value);

}  // namespace obs_track::io
