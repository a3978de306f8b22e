#pragma once
// Where a study keeps its cases and what state each is in, read from the folder alone, so that a
// study killed at any moment (kill -9 included) is picked up again without losing or repeating a
// finished case: OUT/cases/case_NNNN/ appears only when the case is complete (its run folder is
// renamed into place), case_NNNN.partial/ holds an unfinished spreading run and its checkpoint,
// case_NNNN.running names the process working on it, case_NNNN.failed the error of a failed one.
#include <filesystem>
#include <string>
#include <vector>

#include "study/study_plan.hpp"

namespace spreadsim::study {

enum class CaseState { pending, running, partial, done, failed };
std::string to_string(CaseState state);

class CaseStore {
 public:
  explicit CaseStore(std::filesystem::path study_folder);
  CaseState state(const StudyCase& c) const;
  std::filesystem::path run_folder(const StudyCase& c) const { return cases_ / c.name; }
  std::filesystem::path partial_folder(const StudyCase& c) const { return cases_ / (c.name + ".partial"); }
  std::filesystem::path lock_file(const StudyCase& c) const { return cases_ / (c.name + ".running"); }
  std::filesystem::path failure_file(const StudyCase& c) const { return cases_ / (c.name + ".failed"); }
  std::filesystem::path log_file(const StudyCase& c) const { return cases_ / (c.name + ".log"); }
  const std::filesystem::path& folder() const { return folder_; }

 private:
  std::filesystem::path folder_, cases_;
};

}  // namespace spreadsim::study
