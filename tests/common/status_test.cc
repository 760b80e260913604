// rotorwake::Status: the default is ok, each failure keeps its code and message, and context is
// prefixed without changing the code.
#include "rotorwake/status.h"

#include <gtest/gtest.h>

namespace rotorwake {
namespace {

TEST(Status, DefaultAndOkAreOkWithoutMessage) {
  const Status a;
  const Status b = Status::Ok();
  EXPECT_TRUE(a.ok());
  EXPECT_TRUE(b.ok());
  EXPECT_EQ(a.code(), Status::Code::kOk);
  EXPECT_TRUE(b.message().empty());
}

TEST(Status, EachFailureKeepsItsCodeAndMessage) {
  const struct {
    Status status;
    Status::Code code;
  } cases[] = {
      {Status::Error("cannot write 'a.csv'"), Status::Code::kFailed},
      {Status::InvalidInput("cannot write 'a.csv'"), Status::Code::kInvalidInput},
      {Status::NumericalFailure("cannot write 'a.csv'"), Status::Code::kNumericalFailure},
      {Status::Unavailable("cannot write 'a.csv'"), Status::Code::kUnavailable},
      {Status::Interrupted("cannot write 'a.csv'"), Status::Code::kInterrupted},
  };
  for (const auto& c : cases) {
    EXPECT_FALSE(c.status.ok());
    EXPECT_EQ(c.status.code(), c.code);
    EXPECT_EQ(c.status.message(), "cannot write 'a.csv'");
  }
}

TEST(Status, ContextIsPrefixedAndTheCodeKept) {
  const Status s = Status::NumericalFailure("blow-up at step 3").WithContext("wake");
  EXPECT_EQ(s.code(), Status::Code::kNumericalFailure);
  EXPECT_EQ(s.message(), "wake: blow-up at step 3");
  EXPECT_TRUE(Status::Ok().WithContext("wake").ok());
  EXPECT_TRUE(Status::Ok().WithContext("wake").message().empty());
}

}  // namespace
}  // namespace rotorwake
