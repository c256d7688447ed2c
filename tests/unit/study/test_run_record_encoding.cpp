// SPDX-License-Identifier: GPL-3.0-or-later
// A run record's exact encoding (study/campaign.hpp), the bytes an MPI worker sends its runs back in.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "tiltrotor/study/campaign.hpp"

namespace tiltrotor {
namespace {

std::uint64_t Bits(double v) { return std::bit_cast<std::uint64_t>(v); }

TEST(RunRecordEncoding, ReadsBackBitForBit) {
  using namespace std::string_literals;
  const double payload_nan = std::bit_cast<double>(std::uint64_t{0xFFF8000000012345ULL});  // negative, with a payload
  RunRecord r{1L << 40, 0xFFFFFFFFFFFFFFFFULL,
              {0.1, -0.0, std::numeric_limits<double>::denorm_min(), -std::numeric_limits<double>::infinity()},
              "diverged", {payload_nan, std::nan(""), 1.0 / 3.0}, true,
              "trim: residual 1e-3, \"x\"\nsecond line\0with a NUL"s};
  ASSERT_NE(r.reason.find('\0'), std::string::npos);
  const std::string bytes = EncodeRunRecord(r);
  const RunRecord back = DecodeRunRecord(bytes);
  EXPECT_EQ(back.run, r.run);
  EXPECT_EQ(back.seed, r.seed);
  ASSERT_EQ(back.parameters.size(), r.parameters.size());
  for (std::size_t i = 0; i < r.parameters.size(); ++i) EXPECT_EQ(Bits(back.parameters[i]), Bits(r.parameters[i])) << i;
  ASSERT_EQ(back.metrics.size(), r.metrics.size());
  for (std::size_t i = 0; i < r.metrics.size(); ++i) EXPECT_EQ(Bits(back.metrics[i]), Bits(r.metrics[i])) << i;
  EXPECT_EQ(back.status, r.status);
  EXPECT_TRUE(back.pass);
  EXPECT_EQ(back.reason, r.reason);
  // Fixed layout, little-endian 64-bit words: run, seed, 4 + 4 parameter words, status length + 8 bytes,
  // 1 + 3 metric words, the pass byte, reason length + its bytes.
  EXPECT_EQ(bytes.size(), 8u * (2 + 5 + 1 + 4 + 1) + 8 + 1 + r.reason.size());
  EXPECT_EQ(bytes.substr(0, 8), std::string("\0\0\0\0\0\1\0\0", 8));  // run 2^40
  const RunRecord negative = DecodeRunRecord(EncodeRunRecord({-3, 0, {}, "completed", {}, false, ""}));
  EXPECT_EQ(negative.run, -3);
  EXPECT_FALSE(negative.pass);
  EXPECT_TRUE(negative.parameters.empty());
  EXPECT_EQ(negative.reason, "");
}

TEST(RunRecordEncoding, RefusesBytesThatAreNotOneRecord) {
  const std::string bytes = EncodeRunRecord({3, 9, {1.5}, "completed", {2.5}, false, "why"});
  for (std::size_t n = 0; n < bytes.size(); ++n)
    EXPECT_THROW(DecodeRunRecord(bytes.substr(0, n)), std::invalid_argument) << n;  // cut short
  EXPECT_THROW(DecodeRunRecord(bytes + '\0'), std::invalid_argument);  // a byte too many
  std::string bad_pass = bytes;
  bad_pass[bytes.size() - 8 - 3 - 1] = 2;  // the pass byte, before the reason's length and text
  EXPECT_THROW(DecodeRunRecord(bad_pass), std::invalid_argument);
  std::string huge = bytes;
  huge[16 + 7] = '\x7f';  // the parameter count's top byte: far more than the bytes hold
  EXPECT_THROW(DecodeRunRecord(huge), std::invalid_argument);
}

}  // namespace
}  // namespace tiltrotor
