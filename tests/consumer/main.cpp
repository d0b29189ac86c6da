// A program outside the matgraph tree, built against the installed package (tests/consumer) or
// with matgraph as a subproject (tests/subproject).
#include <matgraph/matgraph.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  matgraph::EvalOptions o;
  o.resolution = 32;
  matgraph::Maps m = matgraph::evaluate(matgraph::Graph::load(argv[1]), o);
  at::Tensor img = matgraph::render(m);
  std::printf("matgraph %s: render %lld x %lld\n", matgraph::version(), static_cast<long long>(img.size(2)),
              static_cast<long long>(img.size(3)));
  return img.size(2) == 32 ? 0 : 1;
}
