#include "core/digest.hpp"

#include <gtest/gtest.h>

namespace pourlab {
namespace {

// Known answers: FIPS 180-2 for SHA-256, RFC 4231 test case 2 for HMAC-SHA256.
TEST(Digest, Sha256KnownAnswers) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Digest, HmacSha256KnownAnswer) {
  EXPECT_EQ(hmac_sha256_hex("Jefe", "what do ya want for nothing?"),
            "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843");
}

TEST(Digest, EqualityAndRandomBytes) {
  EXPECT_TRUE(digests_equal("abc", "abc"));
  EXPECT_FALSE(digests_equal("abc", "abd"));
  EXPECT_FALSE(digests_equal("abc", "ab"));
  const std::string a = random_bytes(32), b = random_bytes(32);
  EXPECT_EQ(a.size(), 32u);
  EXPECT_NE(a, b);
}

}  // namespace
}  // namespace pourlab
