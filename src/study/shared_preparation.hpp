#pragma once
// A study prepares each distinct powder once. Fill, settle and lift depend on powder, material,
// bed, tool and numerics, not on the kinematic, its frequency or the traverse velocity
// (process/preparation.hpp), so the spreading cases that share a preparation start from one
// prepared state, kept in OUT/preparations/<id>/ and made (or continued, after a kill) before the
// first of them starts. At the same threads per case the results are those of cases run from
// scratch, bit for bit.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "study/case_store.hpp"
#include "study/runner_settings.hpp"

namespace spreadsim::study {

struct SharedPreparation {
  std::string id;                  // process::preparation_id of its cases
  std::filesystem::path folder;    // OUT/preparations/<id>
  std::vector<std::size_t> cases;  // StudyCase::index of the cases that start from it
};

// The preparations that two or more of the plan's spreading cases share (a case whose scenario
// cannot be read is left out: it fails on its own when it runs).
std::vector<SharedPreparation> plan_shared_preparations(const StudyPlan& plan,
                                                        const std::vector<StudyCase>& cases,
                                                        const CaseStore& store);

// Makes the preparations that a case still to start needs and that are not there yet, up to
// `settings.workers` at once. A failed one fails its cases (their .failed file names it and
// holds the tail of its log); returns how many cases that failed.
std::size_t make_shared_preparations(const std::vector<SharedPreparation>& preparations,
                                     const StudyPlan& plan, const std::vector<StudyCase>& cases,
                                     const CaseStore& store, const RunnerSettings& settings);

}  // namespace spreadsim::study
