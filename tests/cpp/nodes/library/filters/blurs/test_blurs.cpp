// Tests of src/nodes/library/filters/blurs (see the source file of the same name).
#include <catch2/catch.hpp>

#include <cctype>
#include <cmath>
#include <initializer_list>
#include <string>

#include "node_helpers.hpp"
#include "support.hpp"

// Each test file's definitions sit in their own namespace: the files of a folder compile together.
namespace mgtest::nodes_blurs {

using namespace matgraph;
using mgtest::avg;
using mgtest::gray;
using mgtest::noise;
using mgtest::Rig;
using mgtest::seal;

TEST_CASE("blurs keep the mean and smooth, highpass centres on grey", "[nodes][filters]") {
  for (const std::string type : {"blur_hq_grayscale", "highpass_grayscale"}) {
    INFO(type);
    Rig r;
    noise(r, "n", 8);
    Node& x = r.add("x", type);
    if (type == "blur_hq_grayscale") x.params["Intensity"] = ParamValue::real(30.0);
    r.link("n", "x", "Source");
    seal(r.g);
    Evaluator ev(r.g);
    EvalOptions o;
    o.resolution = 64;
    auto all = ev.evaluate_all(o);
    at::Tensor in = all.at("n:output"), out = all.at("x:output");
    if (type == "blur_hq_grayscale") {
      CHECK(avg(out) == Approx(avg(in)).margin(1e-5));
      CHECK(out.std().item<double>() < 0.7 * in.std().item<double>());
    } else {
      CHECK(avg(out) == Approx(0.5).margin(0.02));
    }
  }
  CHECK(on_gray("highpass_grayscale", 0.8, "Source") == Approx(0.5).margin(1e-5));
}

TEST_CASE("blur_hq is four directional blurs in a row; highpass subtracts the box blur", "[nodes][filters]") {
  for (int quality : {0, 1}) {
    INFO("quality " << quality);
    Rig r;
    noise(r, "n", 8);
    Node& x = r.add("x", "blur_hq_grayscale");
    x.params["Intensity"] = ParamValue::real(12.0);
    x.params["Quality"] = ParamValue::choice(quality);
    r.link("n", "x", "Source");
    // Directional Blur's intensity is the half-length of its segment: 0.66 x 12 pixels at 256 px.
    auto chain = [&](const std::string& id, std::initializer_list<double> turns) {
      std::string last = "n";
      int k = 0;
      for (double a : turns) {
        const std::string name = id + std::to_string(k++);
        Node& d = r.add(name, "dirmotionblur");
        d.params["intensity"] = ParamValue::real(0.66 * 12.0);
        d.params["mblurangle"] = ParamValue::real(a);
        r.link(last, name, "input1");
        last = name;
      }
      return last;
    };
    const std::string a = chain("a", {0.0, 0.125, 0.25, 0.875}), b = chain("b", {0.0625, 0.4375, 0.1875, 0.3125});
    Node& h = r.add("h", "highpass_grayscale");
    h.params["Radius"] = ParamValue::real(5.0);
    r.link("n", "h", "Source");
    Node& bl = r.add("bl", "blur");
    bl.params["intensity"] = ParamValue::real(5.0);
    r.link("n", "bl", "input1");
    auto all = r.all(64);
    at::Tensor want = quality == 0 ? all.at(a + ":output") : (all.at(a + ":output") + all.at(b + ":output")) * 0.5;
    CHECK((all.at("x:output") - want).abs().max().item<double>() < 1e-5);
    at::Tensor hp = at::clamp(all.at("n:output") - all.at("bl:output") + 0.5, 0.0, 1.0);
    CHECK((all.at("h:output") - hp).abs().max().item<double>() < 1e-5);
  }
}

}  // namespace mgtest::nodes_blurs
