// The one sentence a psplat::Error says, for the tests of bad input: the message a call throws,
// and assertions that a text holds a part (in one line).
#pragma once

#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "model/error.h"

namespace psplat::test {

// The message of the Error `call` throws; an empty string (and a test failure) when it throws none.
inline std::string errorOf(const std::function<void()>& call) {
  try {
    call();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a psplat::Error";
  return "";
}

// Whether `text` contains `part`, saying both when it does not.
inline ::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

// Whether `text` is one line that contains `part`.
inline ::testing::AssertionResult oneSentenceWith(const std::string& text, const std::string& part) {
  if (text.find('\n') != std::string::npos)
    return ::testing::AssertionFailure() << "more than one line: \"" << text << "\"";
  return contains(text, part);
}

// Whether `call` throws an Error whose message is one line that contains `part`.
inline ::testing::AssertionResult throwsOneSentence(const std::function<void()>& call, const std::string& part) {
  return oneSentenceWith(errorOf(call), part);
}

}  // namespace psplat::test
