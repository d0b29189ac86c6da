#include <catch2/catch.hpp>

#include <cstdio>

#include "support.hpp"

using namespace matgraph;

namespace {
std::string tmp(const std::string& ext) { return mgtest::temp_path("." + ext); }
at::Tensor ramp(std::int64_t C) { return at::linspace(0, 1, C * 16 * 24).view({C, 16, 24}); }
}  // namespace

TEST_CASE("images round-trip through every format", "[io]") {
  struct Case {
    std::string ext;
    PixelFormat fmt;
    double tol;
  };
  for (const Case& c : {Case{"png", PixelFormat::UInt8, 0.5 / 255}, Case{"png", PixelFormat::UInt16, 0.5 / 65535},
                        Case{"tif", PixelFormat::UInt8, 0.5 / 255}, Case{"tif", PixelFormat::UInt16, 0.5 / 65535},
                        Case{"tif", PixelFormat::Float32, 0}, Case{"exr", PixelFormat::Float32, 0},
                        Case{"exr", PixelFormat::Half, 1e-3}}) {
    for (std::int64_t C : {1, 3, 4}) {
      INFO(c.ext << " channels " << C << " format " << static_cast<int>(c.fmt));
      std::string path = tmp(c.ext);
      at::Tensor img = ramp(C);
      write_image(path, img, c.fmt);
      at::Tensor back = read_image(path);
      REQUIRE(back.sizes() == img.sizes());
      CHECK((back - img).abs().max().item<double>() <= c.tol + 1e-7);
      std::remove(path.c_str());
    }
  }
}

TEST_CASE("JPEG keeps colour approximately and drops alpha", "[io]") {
  std::string path = tmp("jpg");
  at::Tensor img = at::full({4, 16, 16}, 0.5);
  write_image(path, img);
  at::Tensor back = read_image(path);
  CHECK(back.size(0) == 3);
  CHECK((back - 0.5).abs().max().item<double>() < 0.02);
  std::remove(path.c_str());
}

TEST_CASE("image errors name the file", "[io]") {
  CHECK_THROWS_WITH(read_image("/nonexistent.png"), Catch::Contains("/nonexistent.png"));
  CHECK_THROWS_AS(write_image(tmp("png"), ramp(3), PixelFormat::Float32), IoError);
  CHECK_THROWS_AS(write_image(tmp("exr"), ramp(3), PixelFormat::UInt8), IoError);
  CHECK_THROWS_AS(write_image(tmp("png"), at::zeros({5, 4, 4})), IoError);
  CHECK_THROWS_AS(write_image("/nonexistent/dir/x.png", ramp(3)), IoError);
  std::string junk = tmp("png");
  FILE* f = std::fopen(junk.c_str(), "wb");
  std::fputs("not a png", f);
  std::fclose(f);
  CHECK_THROWS_AS(read_image(junk), IoError);
  std::remove(junk.c_str());
}

TEST_CASE("save_material writes every map and the render", "[io]") {
  std::string dir = mgtest::temp_path("-material");
  EvalOptions o;
  o.resolution = 32;
  Maps m = evaluate(mgtest::example("marble"), o);
  auto files = save_material(dir, m, render(m));
  CHECK(files.size() == 5);  // marble has no height output
  for (const auto& f : files) CHECK(read_image(f).size(1) == 32);
}

TEST_CASE("save_material writes a single render (3 x R x R) in colour, as the batched one", "[io]") {
  // The bug behind `generate` writing grey renders: a 3 x R x R render was indexed as a batch,
  // so its red channel was written as a 1-channel image.
  EvalOptions o;
  o.resolution = 32;
  Maps m = evaluate(mgtest::example("rusted_metal"), o);
  const at::Tensor img = render(m);  // 1 x 3 x 32 x 32
  const std::string single = mgtest::temp_path("-single"), batched = mgtest::temp_path("-batched");
  save_material(single, m, img[0]);
  save_material(batched, m, img);
  const at::Tensor a = read_image(single + "/render.png"), b = read_image(batched + "/render.png");
  REQUIRE(a.sizes() == at::IntArrayRef({3, 32, 32}));
  CHECK(at::equal(a, b));
  CHECK((a - img[0]).abs().max().item<double>() <= 0.5 / 255 + 1e-6);
  CHECK((a[0] - a[2]).abs().max().item<double>() > 0.01);  // a colour render, not grey
}

TEST_CASE("save_material refuses a render that is not the maps' colour image", "[io]") {
  EvalOptions o;
  o.resolution = 32;
  Maps m = evaluate(mgtest::example("marble"), o);
  const at::Tensor img = render(m);
  const std::string dir = mgtest::temp_path("-refused");
  CHECK_THROWS_WITH(save_material(dir, m, img[0][0].unsqueeze(0)), Catch::Contains("render must be"));    // 1 channel
  CHECK_THROWS_WITH(save_material(dir, m, resize_image(img, 16)), Catch::Contains("render must be"));     // other size
  CHECK_THROWS_WITH(save_material(dir, m, img.repeat({2, 1, 1, 1})), Catch::Contains("render must be"));  // other batch
  CHECK_THROWS_WITH(save_material(dir, m, img, "png", PixelFormat::Auto, 1), Catch::Contains("batch item 1"));
}

TEST_CASE("save_material with a graph writes the whole material folder", "[io]") {
  const Graph g = mgtest::example("tiles");
  EvalOptions o;
  o.resolution = 32;
  Maps m = evaluate(g, o);
  const std::string dir = mgtest::temp_path("-folder");
  auto files = save_material(dir, g, m, render(m));
  REQUIRE(files.front() == dir + "/graph.json");
  const Graph back = Graph::load(files.front());
  CHECK(back.nodes().size() == g.nodes().size());
  CHECK(at::allclose(render(evaluate(back, o)), render(m)));
}

TEST_CASE("contact sheets and resizing", "[io]") {
  at::Tensor a = at::zeros({3, 32, 32}), b = at::ones({1, 16, 16});
  at::Tensor sheet = contact_sheet({a, b, a}, 2, 4);
  CHECK(sheet.size(0) == 3);
  CHECK(sheet.size(1) == 2 * 32 + 3 * 4);
  CHECK(sheet.size(2) == 2 * 32 + 3 * 4);
  CHECK(resize_image(a, 8).size(2) == 8);
}

TEST_CASE("a contact sheet puts every image where its layout says", "[io]") {
  std::vector<at::Tensor> images;
  for (int i = 0; i < 7; ++i) images.push_back(at::rand({3, 24, 24}));
  for (bool labelled : {false, true}) {
    std::vector<std::string> labels;
    if (labelled)
      for (int i = 0; i < 7; ++i) labels.push_back("tile " + std::to_string(i));
    std::vector<SheetTile> layout;
    const at::Tensor sheet = contact_sheet(images, 3, 5, labels, &layout);
    REQUIRE(layout.size() == 7);
    CHECK(layout[4].x == 5 + 29);
    CHECK(layout[4].y > layout[0].y);
    for (std::size_t i = 0; i < 7; ++i) {
      INFO("tile " << i << (labelled ? " labelled" : ""));
      REQUIRE(layout[i].size == 24);
      const at::Tensor tile = sheet.narrow(1, layout[i].y, 24).narrow(2, layout[i].x, 24);
      CHECK(at::allclose(tile, images[i]));
    }
    const std::vector<SheetTile> again = contact_sheet_layout(7, 24, 3, 5, labelled);
    CHECK(again.back().y == layout.back().y);
  }
  CHECK_THROWS_AS(contact_sheet_layout(0, 24, 3, 5, false), Error);
}

namespace {
void write_bytes(const std::string& path, const std::string& bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
}
std::string with_header(const std::string& json, const std::string& data) {
  std::string s(8, '\0');
  std::uint64_t n = json.size();
  for (int i = 0; i < 8; ++i) s[i] = static_cast<char>((n >> (8 * i)) & 0xff);
  return s + json + data;
}
}  // namespace

TEST_CASE("safetensors files round-trip tensors of every dtype with metadata", "[io]") {
  std::map<std::string, at::Tensor> t = {
      {"f32", at::randn({3, 4})},
      {"f64", at::randn({2}, at::kDouble)},
      {"f16", at::randn({5, 1}).to(at::kHalf)},
      {"bf16", at::randn({4}).to(at::kBFloat16)},
      {"i64", at::arange(7, at::kLong).view({7, 1, 1})},
      {"u8", at::arange(5, at::kByte)},
      {"flag", at::tensor({1, 0, 1}).to(at::kBool)},
      {"scalar", at::tensor(3.5f).view({})},
      {"empty", at::empty({0, 3})},
  };
  const std::string path = tmp("safetensors");
  write_safetensors(path, t, {{"format", "pt"}, {"note", "matgraph test"}});
  SafeTensors back = read_safetensors(path);
  REQUIRE(back.tensors.size() == t.size());
  for (const auto& [k, v] : t) {
    INFO(k);
    const at::Tensor& b = back.tensors.at(k);
    CHECK(b.scalar_type() == v.scalar_type());
    CHECK(b.sizes() == v.sizes());
    CHECK(at::equal(b, v));
  }
  CHECK(back.metadata.at("note") == "matgraph test");
  std::remove(path.c_str());
}

TEST_CASE("malformed safetensors files are ParseErrors naming the problem", "[io]") {
  const std::string path = tmp("safetensors");
  auto expect = [&](const std::string& bytes, const std::string& needle) {
    INFO(needle);
    write_bytes(path, bytes);
    try {
      read_safetensors(path);
      FAIL("no error");
    } catch (const ParseError& e) {
      CHECK_THAT(e.what(), Catch::Contains(needle));
    }
  };
  expect("abc", "shorter than");
  expect(with_header("{\"a\": 1", ""), "not JSON");
  expect(std::string("\xff\xff\xff\xff\xff\xff\xff\x7f", 8) + "{}", "exceeds");
  expect(with_header(R"({"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]}})", "1234"), "outside");
  expect(with_header(R"({"a":{"dtype":"F32","shape":[3],"data_offsets":[0,8]}})", "12345678"), "bytes for 3");
  expect(with_header(R"({"a":{"dtype":"Q4","shape":[2],"data_offsets":[0,8]}})", "12345678"), "unsupported dtype");
  expect(
      with_header(
          R"({"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]},"b":{"dtype":"F32","shape":[1],"data_offsets":[4,8]}})",
          "12345678"),
      "overlap");
  expect(with_header(R"({"a":{"dtype":"F32","shape":[-2],"data_offsets":[0,8]}})", "12345678"), "non-negative");
  std::remove(path.c_str());
  CHECK_THROWS_AS(read_safetensors(tmp("safetensors")), IoError);
}

TEST_CASE("line plots draw every series inside the axes", "[io]") {
  std::vector<double> falling, rising;
  for (int i = 0; i < 50; ++i) {
    falling.push_back(1.0 / (1 + i));
    rising.push_back(0.01 * (i + 1));
  }
  at::Tensor img = line_plot({{"falling", falling}, {"rising", rising}}, "loss", true, 400, 300);
  REQUIRE(img.sizes() == at::IntArrayRef({3, 300, 400}));
  // Coloured (non-grey) pixels exist: the curves, not just axes and text.
  at::Tensor chroma = std::get<0>(img.max(0)) - std::get<0>(img.min(0));
  CHECK((chroma > 0.3).sum().item<std::int64_t>() > 100);
  // Non-positive values on a log axis are skipped, never drawn at infinity.
  at::Tensor odd = line_plot({{"", {1.0, 0.0, -1.0, 0.5, NAN}}}, "", true);
  CHECK(at::isfinite(odd).all().item<bool>());
  CHECK_THROWS_AS(line_plot({}, "", false, 10, 10), Error);
}

TEST_CASE("rgb_image: grey repeated, alpha dropped, other channel counts refused", "[io]") {
  at::Tensor grey = at::rand({1, 5, 7});
  at::Tensor g3 = rgb_image(grey);
  REQUIRE(g3.sizes() == at::IntArrayRef{3, 5, 7});
  for (int c = 0; c < 3; ++c) CHECK(at::equal(g3[c], grey[0]));
  CHECK(at::equal(rgb_image(at::cat({grey, at::ones_like(grey)}, 0)), g3));  // grey + alpha
  at::Tensor rgba = at::rand({2, 4, 5, 7});
  CHECK(at::equal(rgb_image(rgba), rgba.narrow(1, 0, 3)));  // a batch, alpha dropped
  at::Tensor rgb = at::rand({3, 5, 7});
  CHECK(at::equal(rgb_image(rgb), rgb));
  CHECK_THROWS_AS(rgb_image(at::rand({5, 5, 7})), EvalError);
  CHECK_THROWS_AS(rgb_image(at::rand({5, 7})), EvalError);
}
