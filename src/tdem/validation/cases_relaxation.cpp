// Relaxation-stage verification cases (issue 4). Filled in by the relaxation work.
#include "tdem/validation/validation.hpp"

namespace tdem::validation {

void register_relaxation_cases(std::vector<Case>& /*cases*/) {}

}  // namespace tdem::validation
