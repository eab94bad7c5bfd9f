// armd program: programs in files, checked and run on a running armd over its REST API
// (docs/programs.md "From the command line").
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <thread>

#include "api/api_token.hpp"
#include "app/arm_cli.hpp"
#include "app/http_client.hpp"
#include "app/serve_options.hpp"
#include "app/subcommands.hpp"

namespace armd::app {

namespace {

const ArmCommand kProgram{
    "program",
    "list | export NAME [FILE] | import FILE... | check FILE-or-NAME\n"
    "       | run NAME [--version N] [--step-mode] [--wait] | runs [--limit N]\n"
    "  --url URL          the armd to talk to (default http://127.0.0.1:8080)\n"
    "  --token-file PATH  its API token (default armd serve's: <db>.token)\n"
    "  --json             machine-readable output\n"
    "  check takes a file when one of that name exists, else a saved program's name;\n"
    "  run --step-mode --wait asks for Enter before each step.",
    {}};

constexpr std::string_view kDefaultUrl = "http://127.0.0.1:8080";
constexpr std::string_view kLeaseHolder = "armd program";
constexpr auto kPollInterval = std::chrono::milliseconds(250);
constexpr std::size_t kAny = std::numeric_limits<std::size_t>::max();

struct Session {
    ParsedArgs args;
    ApiClient api;
    bool json = false;
};

using VerbFn = int (*)(Session& session);

struct Verb {
    std::string_view name;
    std::size_t min_positionals;
    std::size_t max_positionals;
    std::vector<OptionSpec> options;  // besides --url, --token-file, --json, --help
    VerbFn run;
};

void print_usage(std::ostream& out) { out << "usage: armd " << kProgram.name << ' ' << kProgram.usage << '\n'; }

// fail() would add the arm commands' common options, which this command does not take.
int usage_error(const std::string& message) {
    std::cerr << "armd " << kProgram.name << ": " << message << '\n';
    print_usage(std::cerr);
    return kExitUsage;
}

int report(bool json, const Error& error) {
    if (error.code == "usage") return usage_error(error.message);
    return fail(kProgram, json, make_error(error.code, describe(error)));
}

int refused(const Session& session, const Error& error) { return report(session.json, error); }

Result<nlohmann::json> read_json_file(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) return make_error("bad_file", file.string() + ": cannot be read");
    std::stringstream text;
    text << in.rdbuf();
    auto document = nlohmann::json::parse(text.str(), nullptr, false);
    if (document.is_discarded() || !document.is_object())
        return make_error("bad_file", file.string() + ": not a JSON object");
    return document;
}

// A whole number of at least 1 given to `option`.
Result<int> positive_count(const ParsedArgs& args, std::string_view option) {
    const auto value = parse_number(args.value(option), option);
    if (!value) return value.error();
    if (*value < 1 || *value > 1e9 || *value != static_cast<int>(*value))
        return make_error("usage", std::string(option) + " takes a whole number of at least 1");
    return static_cast<int>(*value);
}

std::string program_path(std::string_view name) { return "/api/programs/" + url_segment(name); }

// An answer's member, null when it has none: the answers are read, never trusted to be complete.
const nlohmann::json& member(const nlohmann::json& object, const char* key) {
    static const nlohmann::json kNull;
    const auto it = object.find(key);
    return it == object.end() ? kNull : *it;
}

std::string text_of(const nlohmann::json& object, const char* key) {
    const auto& value = member(object, key);
    return value.is_string() ? value.get<std::string>() : "";
}

std::string number_of(const nlohmann::json& object, const char* key) {
    const auto& value = member(object, key);
    return value.is_number() ? value.dump() : "-";
}

// A pass [2, 1] as "2.1"; "" at the top level.
std::string pass_text(const nlohmann::json& pass) {
    std::string out;
    for (const auto& n : pass) out += (out.empty() ? "" : ".") + n.dump();
    return out;
}

// Where an answer (a check's failure, a run) stands: "3.2 (pass 2)".
std::string step_text(const nlohmann::json& at) {
    const std::string passes = pass_text(member(at, "pass"));
    return text_of(at, "step") + (passes.empty() ? "" : " (pass " + passes + ")");
}

int list_programs(Session& s) {
    const auto page = s.api.request("GET", "/api/programs");
    if (!page) return refused(s, page.error());
    if (s.json) {
        print_json(*page);
        return 0;
    }
    for (const auto& p : member(*page, "programs")) {
        std::printf("%-24s v%-4s %3s steps  %s  %s\n", text_of(p, "name").c_str(), number_of(p, "version").c_str(),
                    number_of(p, "step_count").c_str(), text_of(p, "saved_at").c_str(),
                    text_of(p, "description").c_str());
    }
    return 0;
}

// The file format: the program's name, description and steps, in that order.
nlohmann::ordered_json program_file(const nlohmann::json& program) {
    nlohmann::ordered_json file;
    file["name"] = text_of(program, "name");
    file["description"] = text_of(program, "description");
    file["steps"] = nlohmann::ordered_json::parse(member(program, "steps").dump());
    return file;
}

int export_program(Session& s) {
    const std::string_view name = s.args.positionals[0];
    const auto program = s.api.request("GET", program_path(name));
    if (!program) return refused(s, program.error());
    const std::string text = program_file(*program).dump(2) + "\n";
    if (s.args.positionals.size() == 1) {
        std::cout << text;
        return 0;
    }
    const std::filesystem::path file(s.args.positionals[1]);
    std::ofstream out(file);
    if (!(out << text) || !out.flush())
        return refused(s, make_error("bad_file", file.string() + ": cannot be written"));
    std::printf("exported %s version %s to %s\n", std::string(name).c_str(), number_of(*program, "version").c_str(),
                file.c_str());
    return 0;
}

Result<nlohmann::json> import_file(Session& s, const std::filesystem::path& file) {
    auto document = read_json_file(file);
    if (!document) return document.error();
    if (!member(*document, "name").is_string())
        return make_field_error("invalid_program", "name", file.string() + ": no \"name\" to save it under");
    auto saved = s.api.request("PUT", program_path(text_of(*document, "name")), *document);
    if (!saved) return Error{saved.error().code, file.string() + ": " + saved.error().message, saved.error().field,
                             saved.error().context};
    return saved;
}

// Stops at the first file refused: the ones before it are saved, the ones after it not tried.
int import_programs(Session& s) {
    if (auto lease = s.api.take_lease(kLeaseHolder); !lease) return refused(s, lease.error());
    nlohmann::json imported = nlohmann::json::array();
    for (const std::string_view file : s.args.positionals) {
        const auto saved = import_file(s, file);
        if (!saved) {
            (void)s.api.release_lease();
            return refused(s, saved.error());
        }
        imported.push_back(
            {{"name", member(*saved, "name")}, {"version", member(*saved, "version")}, {"file", file}});
        if (!s.json) std::printf("imported %s version %s from %s\n", text_of(*saved, "name").c_str(),
                                 number_of(*saved, "version").c_str(), std::string(file).c_str());
    }
    if (s.json) print_json({{"imported", imported}});
    (void)s.api.release_lease();
    return 0;
}

// A file when one of that name exists (or the name has a '/', which no program's has), else the
// latest saved version of that program.
Result<nlohmann::json> document_to_check(Session& s, std::string_view file_or_name) {
    if (std::filesystem::is_regular_file(file_or_name) || file_or_name.find('/') != std::string_view::npos)
        return read_json_file(file_or_name);
    auto program = s.api.request("GET", program_path(file_or_name));
    if (!program) return program.error();
    return nlohmann::json::parse(program_file(*program).dump());
}

void print_checked_step(const nlohmann::json& step) {
    const bool exact = step.value("exact", true);
    const std::string label = text_of(step, "label");
    std::printf("%-8s %-5s %-12s %8.2f %9.2f%s %8.0f%s\n", text_of(step, "step").c_str(),
                pass_text(member(step, "pass")).c_str(), text_of(step, "kind").c_str(), step.value("start_s", 0.0),
                step.value("duration_s", 0.0), exact ? " " : "*", step.value("peak_ma", 0.0),
                label.empty() ? "" : ("  " + label).c_str());
}

void print_failure(const nlohmann::json& failure) {
    std::string facts;
    for (const char* fact : {"zone", "link"}) {
        if (text_of(failure, fact).empty()) continue;
        facts += std::string(facts.empty() ? " (" : ", ") + fact + " " + text_of(failure, fact);
    }
    std::printf("fails at step %s: %s: %s%s\n", step_text(failure).c_str(), text_of(failure, "code").c_str(),
                text_of(failure, "message").c_str(), facts.empty() ? "" : (facts + ")").c_str());
}

void print_check(const nlohmann::json& check) {
    std::printf("%-8s %-5s %-12s %8s %10s %8s  %s\n", "step", "pass", "kind", "start_s", "duration_s", "peak_mA",
                "label");
    bool inexact = false;
    for (const auto& step : member(check, "steps")) {
        print_checked_step(step);
        inexact = inexact || !step.value("exact", true);
    }
    if (inexact)
        std::printf("* not exact: a wait_ir counts its timeout, a sort_cycle only its move to the measure pose\n");
    std::printf("total %.2f s, peak %.0f mA of a %.0f mA budget\n", check.value("duration_s", 0.0),
                check.value("peak_ma", 0.0), check.value("budget_ma", 0.0));
    if (member(check, "failure").is_object()) print_failure(member(check, "failure"));
}

int check_program(Session& s) {
    const auto document = document_to_check(s, s.args.positionals[0]);
    if (!document) return refused(s, document.error());
    const auto check = s.api.request("POST", "/api/programs/check", *document);
    if (!check) return refused(s, check.error());
    if (s.json) print_json(*check);
    else print_check(*check);
    return check->value("ok", false) ? 0 : kExitRefused;
}

bool is_final(const nlohmann::json& run) {
    const std::string state = text_of(run, "state");
    return state == "completed" || state == "stopped" || state == "aborted" || state == "error" ||
           state == "interrupted";
}

std::string progress_line(const nlohmann::json& run) {
    std::string line = "run " + number_of(run, "id") + " " + text_of(run, "state") + "  " +
                       number_of(run, "steps_done") + "/" + number_of(run, "steps_total") + " steps";
    if (member(run, "step").is_string()) line += "  step " + step_text(run);
    if (!text_of(run, "message").empty()) line += "  " + text_of(run, "message");
    return line;
}

bool awaits_a_step(const nlohmann::json& run) {
    return member(run, "step_mode") == true && text_of(run, "state") == "paused";
}

// In step mode the run waits before every step: Enter runs it, the end of input stops the run.
Result<nlohmann::json> next_step_or_stop(Session& s, const nlohmann::json& run) {
    const std::string next = member(run, "step").is_string() ? "step " + step_text(run) : "the next step";
    std::cerr << "before " << next << ": Enter runs it, Ctrl-D stops the run" << std::endl;
    std::string line;
    const bool go = static_cast<bool>(std::getline(std::cin, line));
    return s.api.request("POST", std::string("/api/program-runs/current/") + (go ? "resume" : "stop"));
}

Result<nlohmann::json> poll_run(Session& s, const nlohmann::json& run) {
    std::this_thread::sleep_for(kPollInterval);  // a poll interval: the REST API has no push
    return s.api.request("GET", "/api/program-runs/" + number_of(run, "id"));
}

int wait_for_run(Session& s, nlohmann::json run) {
    std::string shown;
    while (!is_final(run)) {
        if (const std::string line = progress_line(run); !s.json && line != shown) {
            std::printf("%s\n", line.c_str());
            std::fflush(stdout);
            shown = line;
        }
        auto next = awaits_a_step(run) ? next_step_or_stop(s, run) : poll_run(s, run);
        if (!next) return refused(s, next.error());
        run = std::move(next).value();
    }
    if (s.json) print_json(run);
    else std::printf("%s\n", progress_line(run).c_str());
    return text_of(run, "state") == "completed" ? 0 : kExitRefused;
}

Result<nlohmann::json> run_body(const Session& s) {
    nlohmann::json body = {{"step_mode", s.args.has("--step-mode")}};
    if (s.args.has("--version")) {
        const auto version = positive_count(s.args, "--version");
        if (!version) return version.error();
        body["version"] = *version;
    }
    return body;
}

int run_program_verb(Session& s) {
    const auto body = run_body(s);
    if (!body) return refused(s, body.error());
    if (auto lease = s.api.take_lease(kLeaseHolder); !lease) return refused(s, lease.error());
    const auto run = s.api.request("POST", program_path(s.args.positionals[0]) + "/run", *body);
    int status = 0;
    if (!run) status = refused(s, run.error());
    else if (s.args.has("--wait")) status = wait_for_run(s, *run);
    else if (s.json) print_json(*run);
    else std::printf("run %s of %s version %s started\n", number_of(*run, "id").c_str(),
                     text_of(*run, "program").c_str(), number_of(*run, "version").c_str());
    // A lease left behind ends by itself after its timeout: no reason to change the status.
    (void)s.api.release_lease();
    return status;
}

int list_runs(Session& s) {
    int limit = 20;
    if (s.args.has("--limit")) {
        const auto given = positive_count(s.args, "--limit");
        if (!given) return refused(s, given.error());
        limit = *given;
    }
    const auto page = s.api.request("GET", "/api/program-runs?limit=" + std::to_string(limit));
    if (!page) return refused(s, page.error());
    if (s.json) {
        print_json(*page);
        return 0;
    }
    for (const auto& r : member(*page, "runs")) {
        std::printf("%6s  %-24s v%-4s %-11s %3s/%-3s  %s  %s\n", number_of(r, "id").c_str(),
                    text_of(r, "program").c_str(), number_of(r, "version").c_str(), text_of(r, "state").c_str(),
                    number_of(r, "steps_done").c_str(), number_of(r, "steps_total").c_str(),
                    text_of(r, "started_at").c_str(), text_of(r, "message").c_str());
    }
    return 0;
}

const std::vector<Verb>& verbs() {
    static const std::vector<Verb> kVerbs = {
        {"list", 0, 0, {}, list_programs},
        {"export", 1, 2, {}, export_program},
        {"import", 1, kAny, {}, import_programs},
        {"check", 1, 1, {}, check_program},
        {"run", 1, 1, {{"--wait", 0}, {"--step-mode", 0}, {"--version", 1}}, run_program_verb},
        {"runs", 0, 0, {{"--limit", 1}}, list_runs},
    };
    return kVerbs;
}

// The token file armd serve writes when started without --db or --token-file.
std::filesystem::path default_token_file() {
    const auto defaults = parse_token_options({});
    return defaults ? defaults->token_file : std::filesystem::path("armd.db.token");
}

Result<Session> open_session(ParsedArgs args) {
    const bool json = args.has("--json");
    const std::filesystem::path token_file =
        args.has("--token-file") ? std::filesystem::path(args.value("--token-file")) : default_token_file();
    auto token = api::read_token(token_file);
    if (!token) {
        return make_error(token.error().code,
                          token.error().message + " (armd serve writes it at its first start; --token-file names it)");
    }
    auto api = ApiClient::open(args.has("--url") ? args.value("--url") : kDefaultUrl, std::move(token).value());
    if (!api) return api.error();
    return Session{std::move(args), std::move(api).value(), json};
}

int run_verb(const Verb& verb, Args args) {
    std::vector<OptionSpec> specs = {{"--url", 1}, {"--token-file", 1}, {"--json", 0}, {"--help", 0}};
    specs.insert(specs.end(), verb.options.begin(), verb.options.end());
    auto parsed = parse_args(args, specs);
    if (!parsed) return usage_error(parsed.error().message);
    if (parsed->has("--help")) {
        print_usage(std::cout);
        return 0;
    }
    const std::size_t given = parsed->positionals.size();
    if (given < verb.min_positionals || given > verb.max_positionals)
        return usage_error("wrong number of arguments for " + std::string(verb.name));
    const bool json = parsed->has("--json");
    auto session = open_session(std::move(parsed).value());
    if (!session) return report(json, session.error());
    return verb.run(*session);
}

}  // namespace

int run_program(Args args) {
    if (args.empty()) return usage_error("which program command?");
    if (args[0] == "--help" || args[0] == "-h") {
        print_usage(std::cout);
        return 0;
    }
    for (const Verb& verb : verbs()) {
        if (verb.name == args[0]) return run_verb(verb, args.subspan(1));
    }
    return usage_error("unknown program command '" + std::string(args[0]) + "'");
}

}  // namespace armd::app
