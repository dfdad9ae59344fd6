#include "cli/seed_option.h"

#include <cerrno>
#include <cstdlib>

namespace shadecheck::cli {

void addSeedOption(CLI::App& command, std::optional<std::uint64_t>& seed, const std::string& description) {
    command.add_option_function<std::string>(
        "--seed",
        [&seed](const std::string& text) {
            const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
            errno = 0;
            const unsigned long long value = digits ? std::strtoull(text.c_str(), nullptr, 10) : 0;
            if (!digits || errno == ERANGE)
                throw CLI::ValidationError("--seed", "'" + text + "' is not an integer in [0, 18446744073709551615]");
            seed = value;
        },
        description);
}

}  // namespace shadecheck::cli
