// Malformed texts for a reader that throws floquet::InputError: each must be refused naming the
// source, the line and the field, with the reason in the message.
//
//   expect_refused({{"format: x\n", "format", "unsupported"}}, aqua::parse_parameters);
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "floquet/errors.hpp"

namespace floquet::testing {

struct RefusedText {
  const char* text;
  const char* field;   // InputError::field()
  const char* reason;  // a part of InputError::reason()
};

// Parses every case as "bad.yaml" with parse(text, source).
template <typename Parse>
void expect_refused(std::initializer_list<RefusedText> cases, Parse parse) {
  for (const RefusedText& c : cases) {
    try {
      parse(std::string(c.text), std::string("bad.yaml"));
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const floquet::InputError& e) {
      EXPECT_EQ(e.file(), "bad.yaml");
      EXPECT_EQ(e.field(), c.field) << e.what();
      EXPECT_NE(e.reason().find(c.reason), std::string::npos) << e.what();
      EXPECT_GT(e.line(), 0) << e.what();
    }
  }
}

}  // namespace floquet::testing
