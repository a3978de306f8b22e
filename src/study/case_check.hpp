#pragma once
// A study's cases checked before any runs: each case's scenario (the base with its overrides)
// read and resolved as its run would start, so that a misspelt key or an impossible value shows
// at once for every case it touches, not as failed cases hours later.
#include <string>
#include <vector>

#include "study/study_plan.hpp"

namespace spreadsim::study {

struct CaseProblem {
  std::string case_name;
  std::string error;
};

// The problems of `cases`, in their order; none when every case would start.
std::vector<CaseProblem> check_cases(const StudyPlan& plan, const std::vector<StudyCase>& cases);

}  // namespace spreadsim::study
