#include "io/exit_status.h"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

#include "io/atomic_file.h"

namespace shadecheck {
namespace {

class MalformedThing : public std::runtime_error, public BadInput {
public:
    using std::runtime_error::runtime_error;
};

// The exit code and message reportFailure gives for `error` thrown by a tool named "tool".
template <typename Error>
std::pair<int, std::string> outcomeOf(const Error& error) {
    std::ostringstream err;
    int code = -1;
    try {
        throw error;
    } catch (...) {
        code = reportFailure("tool", err);
    }
    return {code, err.str()};
}

TEST(ExitStatus, BadInputIsTwoAndEverythingElseThree) {
    EXPECT_EQ(outcomeOf(MalformedThing("scene.json: /camera: expected an object")),
              std::make_pair(2, std::string("tool: scene.json: /camera: expected an object\n")));
    EXPECT_EQ(outcomeOf(std::invalid_argument("--size: 'x' is not an integer")),
              std::make_pair(2, std::string("tool: --size: 'x' is not an integer\n")));
    EXPECT_EQ(outcomeOf(OutputRefused("refusing to replace 'out': it is a symbolic link")).first, 2);
    EXPECT_EQ(outcomeOf(FileWriteError("cannot write 'r.json': No space left on device")),
              std::make_pair(3, std::string("tool: cannot write 'r.json': No space left on device\n")));
    EXPECT_EQ(outcomeOf(std::runtime_error("an invariant broke")),
              std::make_pair(3, std::string("tool: internal error: an invariant broke\n")));
    EXPECT_EQ(outcomeOf(42).first, 3);
}

}  // namespace
}  // namespace shadecheck
