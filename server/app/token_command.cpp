// armd token: the page's address with the API token again, as the start that created the token
// printed it.
#include <iostream>

#include "api/api_token.hpp"
#include "app/page_address.hpp"
#include "app/serve_options.hpp"
#include "app/subcommands.hpp"

namespace armd::app {

namespace {

const char* const kTokenUsage =
    "usage: armd token [--db PATH] [--token-file PATH] [--listen HOST:PORT]\n"
    "                  [--tls-cert FILE --tls-key FILE]\n"
    "  prints the page's address with the API token, as the first armd serve printed it.\n"
    "  The options are armd serve's, with its defaults: give the ones it was started with\n"
    "  (the token file is <db>.token unless --token-file was given).\n";

}  // namespace

int run_token(Args args) {
    const auto options = parse_token_options(args);
    if (!options) {
        std::cerr << "armd token: " << options.error().message << "\n\n" << kTokenUsage;
        return 2;
    }
    if (options->help) {
        std::cout << kTokenUsage;
        return 0;
    }
    const auto token = api::read_token(options->token_file);
    if (!token) {
        std::cerr << "armd token: " << token.error().message << " (armd serve creates it at its first start)\n";
        return 1;
    }
    std::cout << "page: " << page_address(options->address, options->port, !options->tls_cert.empty(), *token) << '\n';
    return 0;
}

}  // namespace armd::app
