#include <cstdio>
#include "app_entry.hpp"
namespace gyropanel::app {
int run_cockpit(int, char**) { std::fprintf(stderr, "not yet\n"); return 2; }
}
