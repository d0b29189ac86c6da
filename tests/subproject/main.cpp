// A program of a project that builds matgraph as a subproject (add_subdirectory), in C++20.
#include <matgraph/matgraph.hpp>

#include <cstdio>

static_assert(__cplusplus >= 202002L, "the parent project's C++20 applies to its own targets");

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  matgraph::EvalOptions o;
  o.resolution = 32;
  matgraph::Maps m = matgraph::evaluate(matgraph::Graph::load(argv[1]), o);
  at::Tensor img = matgraph::render(m);
  std::printf("matgraph %s as a subproject: render %lld x %lld\n", matgraph::version(),
              static_cast<long long>(img.size(2)), static_cast<long long>(img.size(3)));
  return img.size(2) == 32 ? 0 : 1;
}
