// The scalp face list: white space or commas, repeats and any order; a token
// that is not a whole number (including one that only starts as one), an
// index out of range or too large for any integer, and an empty list are
// refused naming the file.
#include "io/read_face_list.h"

#include <gtest/gtest.h>

#include "core/error.h"

using namespace hairlod;

namespace {

std::string error_of(std::string_view text) {
  try {
    parse_face_list(text, 10, "faces.txt");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(FaceList, SeparatorsRepeatsAndOrder) {
  EXPECT_EQ(parse_face_list("3, 1\n1\t9\r\n0,,", 10, "f"), (std::vector<int>{0, 1, 3, 9}));
}

TEST(FaceList, BadTokensAreRefused) {
  EXPECT_EQ(error_of("1 5abc"), "faces.txt: not a face index: '5abc'");
  EXPECT_EQ(error_of("1 -1"), "faces.txt: face -1 out of range (the head has 10)");
  EXPECT_EQ(error_of("10"), "faces.txt: face 10 out of range (the head has 10)");
  EXPECT_EQ(error_of("99999999999999999999999"), "faces.txt: face 99999999999999999999999 out of range (the head has 10)");
  EXPECT_EQ(error_of(" ,\n"), "faces.txt: face list is empty");
  EXPECT_EQ(error_of("1.5"), "faces.txt: not a face index: '1.5'");
}
