#include "study/case_check.hpp"

#include <exception>

#include "core/config.hpp"
#include "process/scenario_check.hpp"

namespace spreadsim::study {

std::vector<CaseProblem> check_cases(const StudyPlan& plan, const std::vector<StudyCase>& cases) {
  std::vector<CaseProblem> problems;
  for (const StudyCase& c : cases) {
    try {
      ConfigDocument document = case_document(plan, c);
      process::check_scenario(document);
    } catch (const std::exception& e) {
      problems.push_back({c.name, e.what()});
    }
  }
  return problems;
}

}  // namespace spreadsim::study
