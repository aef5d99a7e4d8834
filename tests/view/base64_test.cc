#include "view/base64.h"

#include <string>

#include <gtest/gtest.h>

namespace wearlab::view {
namespace {

// The test vectors of RFC 4648 §10, with each padding length.
TEST(Base64, EncodesTheRfc4648TestVectors) {
  EXPECT_EQ(base64_encode(""), "");
  EXPECT_EQ(base64_encode("f"), "Zg==");
  EXPECT_EQ(base64_encode("fo"), "Zm8=");
  EXPECT_EQ(base64_encode("foo"), "Zm9v");
  EXPECT_EQ(base64_encode("foob"), "Zm9vYg==");
  EXPECT_EQ(base64_encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64_encode("foobar"), "Zm9vYmFy");
}

// Bytes above 0x7f and zero bytes use the last letters of the alphabet ('+', '/') as Python's
// base64.b64encode(b"\xfb\xff\x00\xff") = "+/8A/w==" does.
TEST(Base64, EncodesHighAndZeroBytesAsPythonDoes) {
  EXPECT_EQ(base64_encode(std::string("\xfb\xff\x00\xff", 4)), "+/8A/w==");
}

}  // namespace
}  // namespace wearlab::view
