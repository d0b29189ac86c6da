// Training: teacher forcing, AdamW, validation, best checkpoint, resumable state, logs.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>

#include "core/adam.hpp"
#include "matgraph/io.hpp"
#include "models/impl.hpp"
#include "models/training_data.hpp"

namespace matgraph {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using namespace models_detail;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::vector<at::Tensor> values_of(const std::map<std::string, at::Tensor>& ps) {
  std::vector<at::Tensor> out;
  for (const auto& [k, p] : ps) out.push_back(p);
  return out;
}

/// AdamW (betas 0.9, 0.99) over a part's tensors, with their names (the saved state's keys) and a
/// learning-rate multiplier per tensor.
struct AdamW : core_detail::Adam {
  std::vector<std::string> names;
  std::vector<double> scale;  // per tensor learning-rate multiplier
  explicit AdamW(const std::map<std::string, at::Tensor>& ps) : Adam(values_of(ps), {0.9, 0.99, 1e-8, false}) {
    for (const auto& [k, p] : ps) names.push_back(k);
  }
  void step(double lr, double wd) { Adam::step(lr, wd, scale); }
};

struct SavedState {
  bool found = false, done = false;
  int epoch = 0;
  std::int64_t step = 0;  // global step within the part
  double best = -1.0;
};

std::string state_path(const std::string& out, ModelPart p) {
  return (fs::path(out) / "train_state" / (std::string(to_string(p)) + ".safetensors")).string();
}

void save_state(const std::string& out, ModelPart p, const AdamW& opt, const SavedState& s) {
  fs::create_directories(fs::path(out) / "train_state");
  std::map<std::string, at::Tensor> t;
  for (std::size_t i = 0; i < opt.names.size(); ++i) {
    t["w." + opt.names[i]] = opt.params[i].detach().contiguous();
    t["m." + opt.names[i]] = opt.m[i].contiguous();
    t["v." + opt.names[i]] = opt.v[i].contiguous();
  }
  write_safetensors(state_path(out, p), t,
                    {{"format", "matgraph.train_state"},
                     {"epoch", std::to_string(s.epoch)},
                     {"step", std::to_string(s.step)},
                     {"adam_t", std::to_string(opt.t)},
                     {"best", fmt::format("{:.17g}", s.best)},
                     {"done", s.done ? "1" : "0"}});
}

SavedState load_state(const std::string& out, ModelPart p, AdamW& opt) {
  SavedState s;
  const std::string path = state_path(out, p);
  if (!fs::exists(path)) return s;
  SafeTensors st = read_safetensors(path);
  s.found = true;
  s.done = st.metadata.at("done") == "1";
  s.best = std::stod(st.metadata.at("best"));
  // A finished part keeps the weights saved as its best: the state holds its last ones.
  if (s.done) return s;
  at::NoGradGuard ng;
  for (std::size_t i = 0; i < opt.names.size(); ++i) {
    for (auto [prefix, dst] :
         {std::pair<const char*, at::Tensor*>{"w.", &opt.params[i]}, {"m.", &opt.m[i]}, {"v.", &opt.v[i]}}) {
      auto it = st.tensors.find(prefix + opt.names[i]);
      if (it == st.tensors.end() || it->second.sizes() != dst->sizes())
        throw ModelError(fmt::format("{}: training state does not match the model (tensor '{}')", path, opt.names[i]));
      dst->copy_(it->second);
    }
  }
  s.epoch = std::stoi(st.metadata.at("epoch"));
  s.step = std::stoll(st.metadata.at("step"));
  opt.t = std::stoll(st.metadata.at("adam_t"));
  return s;
}

/// Batches of one epoch: shuffled, grouped by similar length (less padding), batch order shuffled.
std::vector<std::vector<std::int64_t>> epoch_batches(ModelPart part, const SplitData& data, int batch,
                                                     std::uint64_t seed) {
  std::vector<std::int64_t> idx(data.samples.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::mt19937_64 rng(seed);
  std::shuffle(idx.begin(), idx.end(), rng);
  const std::size_t group = static_cast<std::size_t>(batch) * 32;
  for (std::size_t g = 0; g < idx.size(); g += group) {
    auto e = idx.begin() + static_cast<std::ptrdiff_t>(std::min(idx.size(), g + group));
    std::stable_sort(idx.begin() + static_cast<std::ptrdiff_t>(g), e, [&](std::int64_t a, std::int64_t b) {
      return sample_length(part, data, a) < sample_length(part, data, b);
    });
  }
  // At most `batch` sequences, and at most batch x 320 padded tokens (long parameter sequences
  // come in smaller batches: attention memory grows with the square of the length).
  const std::int64_t budget = static_cast<std::int64_t>(batch) * 320;
  std::vector<std::vector<std::int64_t>> out;
  std::vector<std::int64_t> cur;
  std::int64_t longest = 0;
  for (std::int64_t i : idx) {
    const std::int64_t len = sample_length(part, data, i);
    if (!cur.empty() && (static_cast<int>(cur.size()) == batch ||
                         static_cast<std::int64_t>(cur.size() + 1) * std::max(longest, len) > budget)) {
      out.push_back(std::move(cur));
      cur.clear();
      longest = 0;
    }
    cur.push_back(i);
    longest = std::max(longest, len);
  }
  if (!cur.empty()) out.push_back(std::move(cur));
  std::shuffle(out.begin(), out.end(), rng);
  return out;
}

double validate(ModelPart part, const Model& model, const SplitData& val, int batch) {
  if (val.samples.empty()) return -1.0;
  at::NoGradGuard ng;
  double sum = 0.0;
  std::int64_t count = 0;
  for (const auto& idx : epoch_batches(part, val, batch, 1)) {
    Batch b = make_batch(part, val, idx, model.vocabulary(), 0.0, 0);
    if (b.count == 0) continue;
    sum += batch_loss(part, model, b).item<double>() * static_cast<double>(b.count);
    count += b.count;
  }
  return count ? sum / static_cast<double>(count) : -1.0;
}

struct LogRow {
  std::string part;
  int epoch;
  std::int64_t step;
  double lr, train, val, best, elapsed;
};

void write_log(const std::string& out, const std::vector<LogRow>& rows, TrainReport& rep) {
  std::string csv = "part,epoch,step,lr,train_loss,val_loss,best_val_loss,elapsed_s\n";
  for (const auto& r : rows)
    csv += fmt::format("{},{},{},{:.3g},{:.5f},{:.5f},{:.5f},{:.1f}\n", r.part, r.epoch, r.step, r.lr, r.train, r.val,
                       r.best, r.elapsed);
  rep.log_csv = (fs::path(out) / "train_log.csv").string();
  write_text_atomic(rep.log_csv, csv);
  std::vector<PlotSeries> series;
  for (const char* p : {"nodes", "edges", "params"}) {
    PlotSeries tr{std::string(p) + " train", {}}, va{std::string(p) + " val", {}};
    for (const auto& r : rows)
      if (r.part == p) {
        tr.values.push_back(r.train);
        va.values.push_back(r.val > 0 ? r.val : std::nan(""));
      }
    if (!tr.values.empty()) {
      series.push_back(tr);
      series.push_back(va);
    }
  }
  if (series.empty()) return;
  rep.loss_png = (fs::path(out) / "loss.png").string();
  try {
    write_image(rep.loss_png, line_plot(series, "loss per validation (cross-entropy per token)", true));
  } catch (const Error& e) {
    logger()->warn("could not draw the loss curve: {}", e.what());
  }
}

std::vector<LogRow> read_log(const std::string& out) {
  std::vector<LogRow> rows;
  std::ifstream f(fs::path(out) / "train_log.csv");
  std::string line;
  std::getline(f, line);
  while (std::getline(f, line)) {
    LogRow r{};
    char part[16] = {};
    if (std::sscanf(line.c_str(), "%15[^,],%d,%ld,%lf,%lf,%lf,%lf,%lf", part, &r.epoch, &r.step, &r.lr, &r.train,
                    &r.val, &r.best, &r.elapsed) == 8) {
      r.part = part;
      rows.push_back(r);
    }
  }
  return rows;
}

void check_train_options(const TrainOptions& o) {
  if (o.data.empty()) throw Error("train: no dataset folder given");
  if (o.out.empty()) throw Error("train: no model folder given");
  if (!(o.condition_lr_scale > 0) || o.condition_lr_scale > 1000)
    throw Error("train: condition_lr_scale must be in (0, 1000]");
  if (o.max_steps < 0) throw Error("train: max_steps must be 0 (no limit) or positive");
  if (o.epochs < 1 || o.batch < 1 || !(o.lr > 0) || o.validations_per_epoch < 1)
    throw Error("train: epochs, batch, learning rate and validations per epoch must be positive");
  if (o.parts.empty()) throw Error("train: no model part chosen");
}

// The model to train: the one in o.out (which must read the dataset's conditions), a copy of
// o.init (widened to the dataset's longer condition where it reads a prefix of it), or a new one
// with a vocabulary fitted to (up to 8000 of) the training graphs.
std::unique_ptr<Model> open_model(const TrainOptions& o, const Dataset& train_ds,
                                  const std::vector<std::int64_t>& train_which, bool existing,
                                  std::int64_t& kept_statistics) {
  kept_statistics = 0;
  const json manifest = json::parse(train_ds.manifest_json());
  const json& enc = manifest.at("settings").at("encoder");
  const std::string encoder = enc.at("name").get<std::string>();
  const std::int64_t dim = enc.at("dim").get<std::int64_t>();
  const std::string hash = enc.value("weights_hash", std::string());
  std::unique_ptr<Model> model;
  std::string where = o.out;
  if (existing) {
    model = std::make_unique<Model>(Model::load(o.out));
  } else if (!o.init.empty()) {
    where = o.init;
    model = std::make_unique<Model>(Model::load(o.init));
    kept_statistics = model->condition_dim();
    if (model->encoder() != encoder) model = std::make_unique<Model>(model->with_condition(encoder, dim, hash));
  } else {
    // (ranges beyond the vocabulary's are clamped)
    std::vector<Graph> graphs;
    for (std::int64_t i : choose_samples(static_cast<std::int64_t>(train_which.size()), 8000, o.seed + 1))
      graphs.push_back(train_ds.at(train_which[static_cast<std::size_t>(i)]).graph);
    model = std::make_unique<Model>(Vocabulary::fit(graphs), o.config, encoder, dim, o.seed);
  }
  if (model->encoder() != encoder || model->condition_dim() != dim)
    throw ModelError(fmt::format("train: the model in '{}' reads '{}' conditions ({}), the dataset has '{}' ({})",
                                 where, model->encoder(), model->condition_dim(), encoder, dim));
  if (!model->encoder_weights_hash().empty() && !hash.empty() && model->encoder_weights_hash() != hash)
    throw ModelError(fmt::format(
        "train: the model in '{}' reads '{}' vectors of the encoder weights {}, the dataset's are of weights {}", where,
        encoder, model->encoder_weights_hash(), hash));
  // Graph formats differ in what parameter values mean, not in node types or edges: an older
  // model's node and edge parts may be trained on today's graphs, its parameter part not.
  const bool params = std::find(o.parts.begin(), o.parts.end(), ModelPart::Params) != o.parts.end();
  if (model->graph_format() != kGraphFormatVersion && params)
    throw ModelError(fmt::format(
        "train: the model in '{}' speaks graph format {}, the dataset's graphs are read as format {}: training its "
        "parameter model further would mix two meanings of the same parameters; train a new model (another "
        "output folder), or train only its node and edge models",
        where, model->graph_format(), kGraphFormatVersion));
  if (model->encoder_weights_hash().empty()) model->set_encoder_weights_hash(hash);
  return model;
}

// Training of one model part: epochs of shuffled batches, validation at checkpoints (saving the
// best weights and the resumable state), progress reports.
class PartTrainer {
 public:
  PartTrainer(const TrainOptions& o, Model& m, ModelPart part, const SplitData& train, const SplitData& val, json& info,
              std::vector<LogRow>& rows, TrainReport& rep, Clock::time_point t0)
      : o_(o),
        m_(m),
        part_(part),
        train_(train),
        val_(val),
        info_(info),
        rows_(rows),
        rep_(rep),
        t0_(t0),
        epochs_(o.part_epochs.count(part) ? o.part_epochs.at(part) : o.epochs),
        opt_(m.parameters(part)) {
    for (const std::string& n : opt_.names) {
      const bool cond = n.rfind("cond.", 0) == 0 || n.find(".cond.") != std::string::npos;
      opt_.scale.push_back(cond ? o.condition_lr_scale : 1.0);
    }
  }

  // Trains the part and adds it to the report; returns false when the progress callback cancelled.
  bool run() {
    SavedState st;
    if (o_.resume) st = load_state(o_.out, part_, opt_);
    TrainReport::Part pr;
    pr.part = part_;
    pr.epochs = epochs_;
    pr.train_sequences = static_cast<std::int64_t>(train_.samples.size());
    pr.val_sequences = static_cast<std::int64_t>(val_.samples.size());
    pr.skipped = train_.skipped;
    if (st.done) {
      logger()->info("train: {} already finished in the saved state", to_string(part_));
      pr.best_val_loss = st.best;
      rep_.parts.push_back(pr);
      return true;
    }
    plan_steps();
    best_ = st.best;
    step_ = st.step;
    start_ = step_;
    for (int epoch = st.epoch; epoch < epochs_ && step_ < stop_at_ && !stop_; ++epoch) run_epoch(epoch);
    if (!stop_) save_state(o_.out, part_, opt_, {true, true, epochs_, step_, best_});
    pr.steps = step_;
    pr.best_val_loss = best_;
    pr.final_train_loss = running_;
    pr.seconds = since(tp_);
    info_["parts"][to_string(part_)]["seconds"] = pr.seconds;
    rep_.parts.push_back(pr);
    restore_best();
    return !stop_;
  }

 private:
  std::vector<std::vector<std::int64_t>> batches_of(int epoch) const {
    return epoch_batches(
        part_, train_, o_.batch,
        o_.seed * 1000003ULL + static_cast<std::uint64_t>(epoch) * 7919ULL + static_cast<std::uint64_t>(part_));
  }

  // Steps per epoch, the schedule's length and warm-up, the validation checkpoints.
  void plan_steps() {
    // Batches per epoch differ slightly with the shuffle (token budget): use the largest count
    // bound, the first epoch's, and let shorter epochs end early.
    per_epoch_ = static_cast<std::int64_t>(batches_of(0).size());
    total_ = per_epoch_ * epochs_;
    warmup_ = std::min<std::int64_t>(200, std::max<std::int64_t>(1, total_ / 20));
    for (int k = 1; k <= o_.validations_per_epoch; ++k)
      checkpoints_.push_back(per_epoch_ * k / o_.validations_per_epoch);
    stop_at_ = o_.max_steps > 0 ? std::min(total_, o_.max_steps) : total_;
  }

  double lr_at(std::int64_t s) const {
    if (s < warmup_) return o_.lr * static_cast<double>(s + 1) / static_cast<double>(warmup_);
    const double x =
        static_cast<double>(s - warmup_) / static_cast<double>(std::max<std::int64_t>(1, total_ - warmup_));
    return o_.lr * (0.1 + 0.9 * 0.5 * (1.0 + std::cos(M_PI * std::min(1.0, x))));
  }

  void run_epoch(int epoch) {
    const auto batches = batches_of(epoch);
    const std::int64_t n_batches = std::min<std::int64_t>(per_epoch_, static_cast<std::int64_t>(batches.size()));
    for (std::int64_t k = step_ - static_cast<std::int64_t>(epoch) * per_epoch_;
         k < per_epoch_ && step_ < stop_at_ && !stop_; ++k) {
      // (a shorter epoch counts its missing steps as done)
      Batch b = k < n_batches
                    ? make_batch(part_, train_, batches[static_cast<std::size_t>(k)], m_.vocabulary(),
                                 m_.config().condition_dropout, o_.seed + static_cast<std::uint64_t>(step_) * 31ULL,
                                 o_.condition_block_dropout, fill_)
                    : Batch{};
      if (b.count > 0) train_step(b);
      ++step_;
      const std::int64_t in_epoch = step_ - static_cast<std::int64_t>(epoch) * per_epoch_;
      if (step_ >= stop_at_ || std::find(checkpoints_.begin(), checkpoints_.end(), in_epoch) != checkpoints_.end())
        checkpoint(epoch, in_epoch);
      if (o_.progress) report(epoch, in_epoch);
    }
  }

  // Loss, gradients (all-reduced and clipped when asked), one AdamW step.
  void train_step(const Batch& b) {
    for (const auto& [name, p] : params_)
      if (p.grad().defined()) p.mutable_grad().zero_();
    at::Tensor loss = batch_loss(part_, m_, b);
    loss.backward();
    std::vector<at::Tensor> grads;
    for (const auto& [name, p] : params_)
      if (p.grad().defined()) grads.push_back(p.grad());
    if (o_.all_reduce) o_.all_reduce(grads);
    if (o_.clip > 0) {
      double sq = 0.0;
      for (const auto& g : grads) sq += g.pow(2).sum().item<double>();
      const double norm = std::sqrt(sq);
      if (norm > o_.clip)
        for (auto& g : grads) g.mul_(o_.clip / (norm + 1e-12));
    }
    opt_.step(lr_at(step_), o_.weight_decay);
    const double l = loss.item<double>();
    running_ = running_n_ == 0 ? l : 0.98 * running_ + 0.02 * l;
    ++running_n_;
  }

  // Validates; saves the model when it improved (or always, without keep_best), the state and the log.
  void checkpoint(int epoch, std::int64_t in_epoch) {
    last_val_ = validate(part_, m_, val_, o_.batch);
    const double crit = last_val_ >= 0 ? last_val_ : running_;
    const bool improved = best_ < 0 || crit < best_;
    if (improved) best_ = crit;
    if (improved || !o_.keep_best) {
      m_.set_trained(part_, true);
      info_["parts"][to_string(part_)] = {
          {"best_val_loss", best_}, {"val_loss", last_val_}, {"kept", o_.keep_best ? "best" : "last"},
          {"epoch", epoch + 1},     {"step", step_},         {"parameters", m_.num_parameters(part_)},
          {"data", o_.data},        {"command", o_.command}};
      m_.set_training_info(info_.dump());
      m_.save(o_.out);
    }
    SavedState now{true, false, in_epoch == per_epoch_ ? epoch + 1 : epoch, step_, best_};
    save_state(o_.out, part_, opt_, now);
    rows_.push_back({to_string(part_), epoch + 1, step_, lr_at(step_), running_, last_val_, best_, since(t0_)});
    write_log(o_.out, rows_, rep_);
    logger()->info("train: {} epoch {} step {}: train {:.4f}, val {:.4f}, best {:.4f}", to_string(part_), epoch + 1,
                   step_, running_, last_val_, best_);
  }

  // Reports progress; a cancel saves the state and stops.
  void report(int epoch, std::int64_t in_epoch) {
    TrainProgress p;
    p.part = part_;
    p.epoch = epoch + 1;
    p.epochs = epochs_;
    p.step = step_;
    p.steps = total_;
    p.loss = running_;
    p.val_loss = last_val_;
    p.best_val_loss = best_;
    p.elapsed_s = since(tp_);
    p.eta_s =
        step_ > start_ ? p.elapsed_s / static_cast<double>(step_ - start_) * static_cast<double>(total_ - step_) : 0.0;
    if (!o_.progress(p)) {
      stop_ = true;
      rep_.cancelled = true;
      save_state(o_.out, part_, opt_, {true, false, in_epoch == per_epoch_ ? epoch + 1 : epoch, step_, best_});
    }
  }

  // Continue with this part's best weights (the ones saved), not its last ones.
  void restore_best() {
    if (!fs::exists(fs::path(o_.out) / "config.json")) return;
    Model best_model = Model::load(o_.out);
    const auto best_params = best_model.parameters(part_);
    at::NoGradGuard ng;
    for (auto& [name, t] : m_.parameters(part_)) t.copy_(best_params.at(name));
  }

  const TrainOptions& o_;
  Model& m_;
  at::Tensor fill_ = m_.condition_statistics().first;  // what a dropped condition block reads
  const ModelPart part_;
  const SplitData& train_;
  const SplitData& val_;
  json& info_;
  std::vector<LogRow>& rows_;
  TrainReport& rep_;
  const Clock::time_point t0_;
  const Clock::time_point tp_ = Clock::now();
  const int epochs_;
  AdamW opt_;
  const std::map<std::string, at::Tensor> params_ = m_.parameters(part_);
  std::int64_t per_epoch_ = 0, total_ = 0, warmup_ = 0, stop_at_ = 0;
  std::vector<std::int64_t> checkpoints_;  // steps (within an epoch) after which to validate
  double best_ = -1.0, running_ = 0.0, last_val_ = -1.0;
  std::int64_t step_ = 0, start_ = 0, running_n_ = 0;
  bool stop_ = false;
};

// Records the final timings in the saved model (weights stay those of the best validation).
void record_timings(const TrainOptions& o, json& info, const TrainReport& rep) {
  if (!fs::exists(fs::path(o.out) / "config.json")) return;
  Model saved = Model::load(o.out);
  info["seconds"] = rep.seconds;
  saved.set_training_info(info.dump());
  saved.save(o.out);
}

}  // namespace

TrainReport train(const TrainOptions& o) {
  const auto t0 = Clock::now();
  check_train_options(o);
  const ScopedNumThreads threads(o.threads);  // for this call only; 0 keeps the caller's setting

  Dataset train_ds(o.data, "train");
  Dataset val_ds(o.data, "val");
  if (train_ds.size() == 0) throw Error(fmt::format("train: dataset '{}' has no training samples", o.data));
  const auto train_which = choose_samples(train_ds.size(), o.max_samples, o.seed);
  const bool existing = fs::exists(fs::path(o.out) / "config.json");
  if (o.resume && !fs::exists(fs::path(o.out) / "train_state"))
    throw Error(fmt::format("train: --resume, but '{}' holds no saved training state", o.out));
  std::int64_t kept_statistics = 0;
  std::unique_ptr<Model> model = open_model(o, train_ds, train_which, existing, kept_statistics);
  Model& m = *model;
  for (const ConditionBlockDropout& d : o.condition_block_dropout)
    if (d.begin < 0 || d.end <= d.begin || d.end > m.condition_dim() || !(d.p >= 0.0 && d.p < 1.0))
      throw Error(
          fmt::format("train: condition block dropout {}:{}:{} must have 0 <= begin < end <= {} and p in [0, 1)",
                      d.begin, d.end, d.p, m.condition_dim()));
  logger()->info("train: reading {} training and {} validation samples of '{}'", train_which.size(), val_ds.size(),
                 o.data);
  SplitData train_data = prepare_split(train_ds, train_which, m);
  SplitData val_data = prepare_split(val_ds, choose_samples(val_ds.size(), 0, 0), m);
  if (train_data.samples.empty()) throw Error("train: no training sample fits the model's vocabulary and limits");
  if (!existing) {  // (a model started from o.init keeps the statistics of the part it read already)
    at::Tensor c = train_data.conditions;
    at::Tensor mean = c.mean(0), sd = c.std(0);
    if (kept_statistics > 0) {
      const auto [m0, s0] = m.condition_statistics();
      mean.narrow(0, 0, kept_statistics).copy_(m0.narrow(0, 0, kept_statistics));
      sd.narrow(0, 0, kept_statistics).copy_(s0.narrow(0, 0, kept_statistics));
    }
    m.set_condition_statistics(mean, sd);
  }
  logger()->info("train: {} training sequences ({} structures, {} left out), {} validation", train_data.samples.size(),
                 train_data.structures.size(), train_data.skipped, val_data.samples.size());

  TrainReport rep;
  std::vector<LogRow> rows = o.resume ? read_log(o.out) : std::vector<LogRow>{};
  json info = json::parse(m.training_info().empty() ? "{}" : m.training_info());
  if (!o.init.empty() && !existing)  // where the weights started, and that model's own record
    info["init"] = {{"from", o.init}, {"training", json(info)}};
  info["data"] = o.data;
  if (!o.command.empty()) info["command"] = o.command;
  info["train_samples"] = train_data.samples.size();
  info["val_samples"] = val_data.samples.size();
  for (ModelPart part : o.parts)
    if (!PartTrainer(o, m, part, train_data, val_data, info, rows, rep, t0).run()) break;
  rep.seconds = since(t0);
  record_timings(o, info, rep);
  return rep;
}

}  // namespace matgraph
