// Tests of src/nodes/library/filters/adjustments/histogram_range.cpp (see the source file of the same name).
#include <catch2/catch.hpp>

#include <cctype>
#include <cmath>
#include <utility>

#include "node_helpers.hpp"
#include "support.hpp"

// Each test file's definitions sit in their own namespace: the files of a folder compile together.
namespace mgtest::nodes_histogram_range {

using namespace matgraph;
using mgtest::avg;
using mgtest::gray;
using mgtest::Rig;

TEST_CASE("histogram_range compresses values around the position", "[nodes][filters]") {
  CHECK(on_gray("histogram_range", 0.0, "input") == Approx(0.25).margin(1e-6));
  CHECK(on_gray("histogram_range", 1.0, "input") == Approx(0.75).margin(1e-6));
  CHECK(on_gray("histogram_range", 0.3, "input", {{"range", ParamValue::real(1.0)}}) == Approx(0.3).margin(1e-6));
  CHECK(on_gray("histogram_range", 1.0, "input",
                {{"position", ParamValue::real(0.2)}, {"range", ParamValue::real(0.2)}}) == Approx(0.3).margin(1e-6));
  // Near an end the window shrinks to stay centred inside [0,1]: position 0.8, range 1 maps to [0.6, 1.0].
  for (const auto& [x, want] : {std::pair<double, double>{0.0, 0.6}, {0.5, 0.8}, {1.0, 1.0}})
    CHECK(on_gray("histogram_range", x, "input",
                  {{"position", ParamValue::real(0.8)}, {"range", ParamValue::real(1.0)}}) ==
          Approx(want).margin(1e-6));
  CHECK(on_gray("histogram_range", 1.0, "input",
                {{"position", ParamValue::real(0.1)}, {"range", ParamValue::real(0.6)}}) == Approx(0.2).margin(1e-6));
}

}  // namespace mgtest::nodes_histogram_range
