// The spill file (io/spill_file.hpp): what is written reads back whole, in whole pieces, as often
// as asked; it has no name in its directory from the start; a directory it cannot be made in is
// a WriteError naming it.

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "obs_track/io/atomic_file.hpp"
#include "obs_track/io/spill_file.hpp"

namespace fs = std::filesystem;
using obs_track::io::SpillFile;

TEST_CASE("a spill file reads back what was written, in whole pieces, and leaves no name behind", "[io]") {
  const fs::path dir = fs::temp_directory_path() / "obs_track_test_spill";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string expected;
  {
    SpillFile spill(dir);
    CHECK(fs::is_empty(dir));  // nameless from its creation
    for (int i = 0; i < 300000; ++i) {
      const std::string piece = std::to_string(i) + ";";
      spill.write(piece);
      expected += piece;
    }
    CHECK(spill.size() == expected.size());
    for (int pass = 0; pass < 2; ++pass) {
      std::string back;
      std::size_t pieces = 0, short_pieces = 0;
      spill.read_all(
          [&](std::string_view piece) {
            ++pieces;
            if (piece.size() != 4096) ++short_pieces;
            back.append(piece);
          },
          4096);
      CHECK(back == expected);
      CHECK(short_pieces <= 1);  // the last one only
      CHECK(pieces == (expected.size() + 4095) / 4096);
    }
    // Emptied for reuse, it reads back only what is written after.
    spill.clear();
    CHECK(spill.size() == 0);
    spill.write("again");
    std::string back;
    spill.read_all([&](std::string_view piece) { back.append(piece); });
    CHECK(back == "again");
  }
  CHECK(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST_CASE("a spill file in a directory that does not exist is a WriteError naming it", "[io]") {
  const fs::path dir = fs::temp_directory_path() / "obs_track_test_spill_missing" / "deeper";
  try {
    SpillFile spill(dir);
    FAIL("no error");
  } catch (const obs_track::io::WriteError& e) {
    CHECK(std::string(e.what()).find(dir.string()) != std::string::npos);
  }
}
