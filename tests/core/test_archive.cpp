// Checkpoint frames: what is written reads back; a frame of another format or with a flipped
// byte is refused with a message that says which.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lfb/core/archive.hpp"
#include "lfb/core/error.hpp"

namespace lfb {
namespace {

std::string frame_of(const ArchiveWriter& w) {
  std::string out;
  w.write_framed([&](std::string_view piece) { out += piece; });
  return out;
}

std::string refusal(std::string framed) {
  try {
    ArchiveReader r(std::move(framed), "test");
  } catch (const SimulationError& e) {
    return e.what();
  }
  return "";
}

TEST(Archive, WhatIsWrittenReadsBack) {
  ArchiveWriter w;
  w.put(std::uint64_t{42});
  w.put(std::vector<double>{1.5, -2.25});
  w.put(std::string("case"));
  ArchiveReader r(frame_of(w), "test");
  EXPECT_EQ(r.get<std::uint64_t>(), 42u);
  std::vector<double> v;
  r.get(v);
  EXPECT_EQ(v, (std::vector<double>{1.5, -2.25}));
  std::string s;
  r.get(s);
  EXPECT_EQ(s, "case");
  EXPECT_TRUE(r.at_end());
}

TEST(Archive, AFrameOfAnotherFormatIsRefusedByName) {
  ArchiveWriter w;
  w.put(std::uint64_t{1});
  std::string framed = frame_of(w);
  framed[7] = '1';  // the format digit of an older lfb
  EXPECT_NE(refusal(framed).find("another version of lfb (format 1"), std::string::npos)
      << refusal(framed);
}

TEST(Archive, AFlippedByteIsRefused) {
  ArchiveWriter w;
  w.put(std::vector<double>{1.0, 2.0, 3.0});
  std::string framed = frame_of(w);
  framed[20] ^= 0x10;
  EXPECT_NE(refusal(framed).find("checksum mismatch"), std::string::npos) << refusal(framed);
}

}  // namespace
}  // namespace lfb
