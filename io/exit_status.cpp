#include "io/exit_status.h"

#include <exception>
#include <stdexcept>

#include "io/atomic_file.h"

namespace shadecheck {

int reportFailure(std::string_view tool, std::ostream& err) {
    auto line = [&]() -> std::ostream& { return tool.empty() ? err : err << tool << ": "; };
    try {
        throw;
    } catch (const BadInput& e) {
        const auto* error = dynamic_cast<const std::exception*>(&e);
        line() << (error ? error->what() : "bad input") << "\n";
        return 2;
    } catch (const std::invalid_argument& e) {
        line() << e.what() << "\n";
        return 2;
    } catch (const FileWriteError& e) {
        line() << e.what() << "\n";
        return 3;
    } catch (const std::exception& e) {
        line() << "internal error: " << e.what() << "\n";
        return 3;
    } catch (...) {
        line() << "internal error: an exception of unknown type\n";
        return 3;
    }
}

}  // namespace shadecheck
