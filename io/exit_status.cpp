#include "io/exit_status.h"

#include <exception>
#include <stdexcept>

#include "io/atomic_file.h"

namespace shadecheck {

int reportFailure(std::string_view tool, std::ostream& err) {
    try {
        throw;
    } catch (const BadInput& e) {
        const auto* error = dynamic_cast<const std::exception*>(&e);
        err << tool << ": " << (error ? error->what() : "bad input") << "\n";
        return 2;
    } catch (const std::invalid_argument& e) {
        err << tool << ": " << e.what() << "\n";
        return 2;
    } catch (const FileWriteError& e) {
        err << tool << ": " << e.what() << "\n";
        return 3;
    } catch (const std::exception& e) {
        err << tool << ": internal error: " << e.what() << "\n";
        return 3;
    } catch (...) {
        err << tool << ": internal error: an exception of unknown type\n";
        return 3;
    }
}

}  // namespace shadecheck
