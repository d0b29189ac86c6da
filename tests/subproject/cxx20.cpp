// Compiled into the subproject's program next to tests/consumer/main.cpp: the parent project's
// C++20 applies to its own targets, also to those that link matgraph (which itself builds as C++17).
#include <matgraph/matgraph.hpp>

static_assert(__cplusplus >= 202002L, "matgraph must not impose its C++ standard on the parent's targets");
