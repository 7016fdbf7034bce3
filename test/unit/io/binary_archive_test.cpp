#include "ppo_tracking/io/binary_archive.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

namespace ppo_tracking {
namespace {

constexpr char kMagic[9] = "TESTMAGC";

std::string hex(const std::string& bytes) {
  std::string out;
  char digits[3];
  for (const char byte : bytes) {
    std::snprintf(digits, sizeof digits, "%02x", static_cast<unsigned char>(byte));
    out += digits;
  }
  return out;
}

// The encoding is fixed (little-endian, IEEE-754), not the host's layout.
TEST(BinaryArchive, NumbersAreWrittenLittleEndian) {
  BinaryWriter out;
  out.put<std::uint32_t>(0x01020304u);
  out.put<std::int16_t>(-2);
  out.put<double>(1.0);
  out.put<float>(-0.5f);
  const float values[] = {1.0f, 2.0f};
  out.putArray(values, 2);
  out.putString("hi");
  EXPECT_EQ(hex(out.payload()),
            "04030201"          // u32
            "feff"              // i16 -2
            "000000000000f03f"  // 1.0
            "000000bf"          // -0.5f
            "0200000000000000"
            "0000803f00000040"  // count, 1.0f, 2.0f
            "0200000000000000"
            "6869");  // count, "hi"
}

TEST(BinaryArchive, FrameHeaderAndChecksumAreLittleEndian) {
  BinaryWriter out;
  out.put<std::uint8_t>(7);
  const std::string framed = out.frame(kMagic, 3);
  EXPECT_EQ(hex(framed.substr(8, 12)),
            "03000000"
            "0100000000000000");
  EXPECT_EQ(framed[20], 7) << "the payload follows the 20-byte header";
  std::uint64_t checksum = 0;
  for (int i = 0; i < 8; ++i)
    checksum |= std::uint64_t(static_cast<unsigned char>(framed[21 + i])) << (8 * i);
  EXPECT_EQ(checksum, fnv1a64(out.payload().data(), out.payload().size()));
}

TEST(BinaryArchive, RoundTripsExtremeValues) {
  BinaryWriter out;
  out.put<std::int64_t>(std::numeric_limits<std::int64_t>::min());
  out.put<double>(-std::numeric_limits<double>::infinity());
  out.put<float>(std::numeric_limits<float>::denorm_min());
  const std::vector<double> values = {0.1, -0.0, 3e300};
  out.putVector(values);
  out.putString("cpx");
  BinaryReader in(out.frame(kMagic, 1), kMagic, 1, "test");
  EXPECT_EQ(in.get<std::int64_t>(), std::numeric_limits<std::int64_t>::min());
  EXPECT_EQ(in.get<double>(), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(in.get<float>(), std::numeric_limits<float>::denorm_min());
  const std::vector<double> read = in.getVector<double>(3, "values");
  EXPECT_EQ(read, values);
  EXPECT_TRUE(std::signbit(read[1]));
  EXPECT_EQ(in.getString(8, "name"), "cpx");
  in.expectEnd();
}

TEST(BinaryArchive, ArrayLongerThanThePayloadIsMalformed) {
  BinaryWriter out;
  out.put<std::uint64_t>(1000);  // announces 1000 floats, holds none
  BinaryReader in(out.frame(kMagic, 1), kMagic, 1, "test");
  EXPECT_THROW(in.getVector<float>(2000, "values"), BinaryFormatError);
}

}  // namespace
}  // namespace ppo_tracking
