// shadecheck_trade: the speed/accuracy trade runner. Measures every trade axis in one run, prints
// the table with the Pareto front per axis, and writes the JSON of docs/report-schema.md.
//
//   shadecheck_trade [--quick] [--filter TEXT] [--json FILE] [--references DIR]
//
// `shadecheck bench --trade` runs it. Exit codes: 0 success, 2 bad usage or input, 3 internal error.
#include <iostream>
#include <string>
#include <vector>

#include "bench/trade.h"
#include "bench/trade_json.h"
#include "io/atomic_file.h"
#include "io/exit_status.h"
#include "report/build_info.h"
#include "report/report.h"

namespace {

int usage(const std::string& problem) {
    std::cerr << "shadecheck_trade: " << problem << "\n"
              << "usage: shadecheck_trade [--quick] [--filter TEXT] [--json FILE] [--references DIR]\n"
                 "  --quick       small inputs and few repeats (seconds; for tests)\n"
                 "  --filter      only axes whose name contains TEXT (fresnel-gold, fresnel-glass,\n"
                 "                fresnel-inside-glass, blinn-phong-normalization, pow, precision,\n"
                 "                simd, render-path, render-path-spheres, albedo-samples, furnace-samples, table-plain, table-merl, sh-order)\n"
                 "  --json        write the trade JSON here\n"
                 "  --references  folder of reference scenes (default: the source tree's references/)\n"
                 "example: shadecheck_trade --filter fresnel --json trade.json\n";
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace shadecheck;
    trade::TradeOptions options;
    options.references = SHADECHECK_REFERENCES_DIR;
    std::string json;
    std::vector<std::string> args(argv + 1, argv + argc);
    for (std::size_t k = 0; k < args.size(); ++k) {
        const std::string& a = args[k];
        bool hasValue = k + 1 < args.size();
        if (a == "--quick") options.size = trade::TradeSize::Quick;
        else if (a == "--filter" && hasValue) options.axisFilter = args[++k];
        else if (a == "--json" && hasValue) json = args[++k];
        else if (a == "--references" && hasValue) options.references = args[++k];
        else if (a == "--help" || a == "-h") return usage("help") == 2 ? 0 : 0;
        else return usage("unknown or incomplete argument '" + a + "'");
    }
    options.progress = [](const std::string& axis) { std::cerr << "trade: measuring " << axis << "\n"; };
    try {
        trade::TradeRun run = trade::runTrade(options);
        if (run.axes.empty()) return usage("--filter '" + options.axisFilter + "' matches no axis");
        const BuildInfo build = buildInfo();
        const MachineInfo machine = machineInfo();
        run.createdAt = utcTimestamp();
        run.compiler = build.compiler;
        run.flags = build.flags;
        run.commit = build.commit;
        run.cpu = machine.cpu;
        run.hardwareThreads = machine.hardwareThreads;
        trade::printTable(run, std::cout);
        if (!json.empty()) writeFileAtomically(json, trade::toJsonText(run));
        return 0;
    } catch (...) {
        return reportFailure("shadecheck_trade", std::cerr);
    }
}
