// The validators of one (model, preset) run in child processes, for candidates whose code may
// crash or hang the process (a plugin's, a shader's): the parent's loop and the child's.
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "models/registry.h"
#include "plugin/isolated_process.h"
#include "validators/config.h"
#include "validators/result.h"

namespace shadecheck::runner {

// What one child is started with: the comma-separated validators it is to run.
using WorkerArguments = std::function<std::vector<std::string>(const std::string& validators)>;
// The failed verdict of `validator`, whose child ended (crashed, hung, exited) before its result.
using CrashVerdict = std::function<ValidationResult(const std::string& validator, const ChildOutcome& outcome)>;

// The results of `validators`, in order. Each child runs the validators still to do and writes one
// result line each (`source` names it in messages); the one it was running when it ended fails
// (`crashed`), and the rest run in a new child. When `failsAll(outcome)` every validator still to
// do fails on that one outcome (a hang in the model's set-up would hang each of them alike).
std::vector<ValidationResult> runValidatorsIsolated(std::vector<std::string> validators, const WorkerArguments& argv,
                                                    std::chrono::milliseconds timeout, const std::string& source,
                                                    const CrashVerdict& crashed,
                                                    const std::function<bool(const ChildOutcome&)>& failsAll = {});

// In the child: the comma-separated `validators` of `model` at the preset named `preset`, each
// result finished by `finish` (its reproduce line, notes) and written as a protocol line. `tier`,
// `seed` ("derived" or a number) and `precision` ("declared" or a format) are the worker's
// arguments as given. Throws std::invalid_argument for an unknown preset, tier, precision or
// validator.
void runValidatorsInWorker(const ModelEntry& model, const std::string& preset, const std::string& validators,
                           const std::string& tier, const std::string& seed, const std::string& precision,
                           const std::function<void(ValidationResult&, Tier)>& finish);

}  // namespace shadecheck::runner
