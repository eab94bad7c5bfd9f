#pragma once
// A value or an error, for failures a caller is expected to handle (unreachable targets, refused
// commands, bad requests). C++20 has no std::expected, and exceptions would hide these paths.
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace armd {

// A machine-readable code (stable, snake_case: "out_of_reach"), a sentence for people, and the
// request field at fault when one is (a body member or query parameter, "angles_deg"), so a
// client can point at it without parsing the sentence.
struct Error {
    std::string code;
    std::string message;
    std::string field = {};
    // Named facts a client may act on without parsing the sentence, as (member, value): a
    // keep-out refusal's zone and link.
    std::vector<std::pair<std::string, std::string>> context = {};
};

template <typename T>
class [[nodiscard]] Result {
public:
    Result(T value) : state_(std::move(value)) {}
    Result(Error error) : state_(std::move(error)) {}

    bool ok() const { return state_.index() == 0; }
    explicit operator bool() const { return ok(); }

    T& value() & { return std::get<0>(state_); }
    const T& value() const& { return std::get<0>(state_); }
    T&& value() && { return std::get<0>(std::move(state_)); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }

    const Error& error() const { return std::get<1>(state_); }

private:
    std::variant<T, Error> state_;
};

// For operations that return nothing on success.
struct Ok {};
using Status = Result<Ok>;

inline Error make_error(std::string code, std::string message) {
    return Error{std::move(code), std::move(message)};
}

inline Error make_field_error(std::string code, std::string field, std::string message) {
    return Error{std::move(code), std::move(message), std::move(field)};
}

}  // namespace armd
