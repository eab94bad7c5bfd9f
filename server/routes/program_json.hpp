#pragma once
// The programs' shapes on the wire (their schemas: domain_schemas.cpp, "Program" and after),
// shared by the routes and the topics.
#include <nlohmann/json.hpp>

#include "programs/program_check.hpp"
#include "programs/program_run.hpp"
#include "store/programs.hpp"

namespace armd::routes {

nlohmann::json program_version_json(const store::ProgramVersion& version);   // Program
nlohmann::json program_summary_json(const store::ProgramVersion& version);   // ProgramSummary
nlohmann::json program_check_json(const programs::ProgramCheck& check);
nlohmann::json program_run_json(const programs::RunSnapshot& run);
nlohmann::json stored_run_json(const store::ProgramRunRecord& run, bool with_steps);
nlohmann::json run_step_json(const store::ProgramRunStep& step);
nlohmann::json step_event_json(const programs::StepEvent& event);

}  // namespace armd::routes
