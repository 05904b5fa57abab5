#include "planner/integrated/batch_runner.h"

#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>

#include "core/error.h"

extern char** environ;

namespace attache::integrated {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kKilobytesPerMegabyte = 1024.0;
constexpr std::size_t kErrorTail = 400;

struct Job {
  std::size_t index = 0;
  pid_t pid = -1;
  int out_fd = -1, err_fd = -1;
  std::string out, err;
};

std::string stem(const std::string& path) {
  return fs::path(path).stem().string();
}

/// Reads whatever is available on both pipes until both close (children write little).
void drain(Job& job) {
  char buf[65536];
  for (int* fd : {&job.out_fd, &job.err_fd}) {
    if (*fd < 0) continue;
    std::string& sink = fd == &job.out_fd ? job.out : job.err;
    for (;;) {
      const ssize_t n = read(*fd, buf, sizeof buf);
      if (n > 0) {
        sink.append(buf, static_cast<std::size_t>(n));
        continue;
      }
      close(*fd);
      *fd = -1;
      break;
    }
  }
}

Job spawn(const std::string& exe, const std::vector<std::string>& args, std::size_t index) {
  int out[2], err[2];
  if (pipe(out) != 0 || pipe(err) != 0) throw Error(ExitCode::Internal, "batch: pipe failed");
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&fa, err[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&fa, out[0]);
  posix_spawn_file_actions_addclose(&fa, err[0]);
  std::vector<char*> argv;
  std::vector<std::string> all = {exe};
  all.insert(all.end(), args.begin(), args.end());
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  Job job;
  job.index = index;
  const int rc = posix_spawn(&job.pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(out[1]);
  close(err[1]);
  if (rc != 0) {
    close(out[0]);
    close(err[0]);
    throw Error(ExitCode::NoInput, "batch: cannot run " + exe + ": " + std::strerror(rc));
  }
  job.out_fd = out[0];
  job.err_fd = err[0];
  return job;
}

void parse_child(const Job& job, int status, const rusage& ru, RunResult& r) {
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.peak_mb = static_cast<double>(ru.ru_maxrss) / kKilobytesPerMegabyte;
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  r.cpu_seconds = seconds(ru.ru_utime) + seconds(ru.ru_stime);
  try {
    const json j = json::parse(job.out);
    r.solved = j.value("solved", false);
    r.valid = j.value("valid", false);
    r.plan_length = static_cast<int>(j.at("plan").size());
    const json& s = j.at("stats");
    r.seconds = s.value("total_seconds", 0.0);
    r.search_seconds = s.value("search_seconds", 0.0);
    r.geometry_seconds = s.value("geometry_seconds", 0.0);
    r.module_calls = s.value("module_calls", 0L);
    r.relaxed_calls = s.value("relaxed_calls", 0L);
    r.geometric_checks = s.value("geometric_checks", 0L);
    r.failed_checks = s.value("failed_checks", 0L);
    if (!r.valid && j.contains("validation")) r.error = j["validation"].value("reason", "");
  } catch (const std::exception&) {
    r.error = job.err.size() > kErrorTail ? job.err.substr(job.err.size() - kErrorTail) : job.err;
    if (r.error.empty()) r.error = "no JSON result (exit " + std::to_string(r.exit_code) + ")";
  }
}

double percentile_median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string fixed(double v, int digits = 2) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

std::vector<RunResult> run_batch(const BatchOptions& o) {
  if (o.runs < 1) throw UsageError("batch: --runs must be at least 1");
  if (o.jobs < 1) throw UsageError("batch: --jobs must be at least 1");
  std::string exe = o.executable;
  if (exe.empty()) exe = fs::read_symlink("/proc/self/exe").string();
  for (const std::string& p : o.problems)
    if (!fs::is_regular_file(p)) throw FileNotFoundError(p, "no such problem file");

  std::vector<RunResult> results;
  std::vector<std::string> scenes = o.scenes.empty() ? std::vector<std::string>{""} : o.scenes;
  for (const std::string& p : o.problems)
    for (const std::string& s : scenes)
      for (int i = 0; i < o.runs; ++i) {
        RunResult r;
        r.problem = p;
        r.scene = s;
        r.seed = o.seed + static_cast<std::uint64_t>(i);
        results.push_back(r);
      }

  std::vector<Job> running;
  std::size_t next = 0;
  while (next < results.size() || !running.empty()) {
    while (next < results.size() && static_cast<int>(running.size()) < o.jobs) {
      const RunResult& r = results[next];
      std::vector<std::string> args = {"plan",
                                       "--problem",
                                       r.problem,
                                       "--seed",
                                       std::to_string(r.seed),
                                       "--json",
                                       "--threads",
                                       std::to_string(o.threads)};
      if (!r.scene.empty()) args.insert(args.end(), {"--scene", r.scene});
      if (o.time_limit_seconds > 0) {
        args.push_back("--time-limit");
        args.push_back(fixed(o.time_limit_seconds, 3));
      }
      args.insert(args.end(), o.extra_args.begin(), o.extra_args.end());
      running.push_back(spawn(exe, args, next));
      ++next;
    }
    // Children print their JSON only at the end, so reading one to EOF then reaping is fine.
    Job job = std::move(running.front());
    running.erase(running.begin());
    drain(job);
    int status = 0;
    rusage ru{};
    wait4(job.pid, &status, 0, &ru);
    parse_child(job, status, ru, results[job.index]);
  }
  return results;
}

std::vector<BatchRow> aggregate(const std::vector<RunResult>& runs) {
  std::vector<BatchRow> rows;
  for (std::size_t i = 0; i < runs.size();) {
    std::size_t j = i;
    while (j < runs.size() && runs[j].problem == runs[i].problem && runs[j].scene == runs[i].scene)
      ++j;
    BatchRow row;
    row.problem = runs[i].problem;
    row.scene = runs[i].scene;
    row.key = stem(row.problem);
    row.scene_key = row.scene.empty() ? "" : stem(row.scene);
    std::vector<double> t, cpu;
    for (std::size_t k = i; k < j; ++k) {
      const RunResult& r = runs[k];
      ++row.runs;
      row.solved += r.solved;
      row.valid += r.solved && r.valid;
      row.invalid += r.solved && !r.valid;
      t.push_back(r.seconds);
      cpu.push_back(r.cpu_seconds);
      row.plan_length += r.plan_length;
      row.module_calls += static_cast<double>(r.module_calls);
      row.relaxed_calls += static_cast<double>(r.relaxed_calls);
      row.geometric_checks += static_cast<double>(r.geometric_checks);
      row.failed_checks += static_cast<double>(r.failed_checks);
      row.peak_mb = std::max(row.peak_mb, r.peak_mb);
      if (row.first_error.empty() && !(r.solved && r.valid)) row.first_error = r.error;
    }
    const double n = row.runs;
    row.mean = std::accumulate(t.begin(), t.end(), 0.0) / n;
    double var = 0;
    for (double x : t) var += (x - row.mean) * (x - row.mean);
    row.stddev = row.runs > 1 ? std::sqrt(var / (n - 1)) : 0;
    row.median = percentile_median(t);
    row.max = *std::max_element(t.begin(), t.end());
    row.cpu_mean = std::accumulate(cpu.begin(), cpu.end(), 0.0) / n;
    row.cpu_median = percentile_median(cpu);
    row.cpu_max = *std::max_element(cpu.begin(), cpu.end());
    row.plan_length /= n;
    row.module_calls /= n;
    row.relaxed_calls /= n;
    row.geometric_checks /= n;
    row.failed_checks /= n;
    rows.push_back(row);
    i = j;
  }
  return rows;
}

PaperFigures load_paper_figures(const std::string& path) {
  PaperFigures out;
  if (path.empty() || !fs::is_regular_file(path)) return out;
  const YAML::Node root = YAML::LoadFile(path);
  const auto pair_of = [](const YAML::Node& n) {
    return std::make_pair(n[0].as<double>(), n[1].as<double>());
  };
  if (const YAML::Node t = root["tables"])
    for (const auto& kv : t) out[kv.first.as<std::string>()][""] = pair_of(kv.second);
  if (const YAML::Node d = root["dexterity"])
    for (const auto& kv : d)
      for (const char* col : {"without", "with"})
        if (kv.second[col]) out[kv.first.as<std::string>()][col] = pair_of(kv.second[col]);
  return out;
}

std::string format_markdown(const std::vector<BatchRow>& rows, const PaperFigures& paper) {
  std::ostringstream s;
  // Wall-clock columns are what the paper reports; the CPU columns (the child's user + system
  // time) are what a run costs on one core when the machine is loaded. Geometric checks are the
  // calls that reached the geometric modules; relaxed calls are the heuristic's questions,
  // answered without geometry.
  s << "| problem | scene | paper [s] | ours mean ± std [s] | median [s] | max [s] | CPU median "
       "[s] "
       "| CPU max [s] | solved+valid | invalid | plan length | geometric checks (failed) | "
       "relaxed calls | peak [MB] |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const BatchRow& r : rows) {
    std::string column;
    if (r.scene_key == "dexterity") column = "without";
    if (r.scene_key == "dexterity_board") column = "with";
    std::string figure = "–";
    const auto p = paper.find(r.key);
    if (p != paper.end()) {
      auto c = p->second.find(column);
      if (c == p->second.end() && column.empty() && !p->second.empty()) c = p->second.begin();
      if (c != p->second.end()) figure = fixed(c->second.first) + " ± " + fixed(c->second.second);
    }
    s << "| " << r.key << " | " << (r.scene_key.empty() ? "(problem's)" : r.scene_key) << " | "
      << figure << " | " << fixed(r.mean) << " ± " << fixed(r.stddev) << " | " << fixed(r.median)
      << " | " << fixed(r.max) << " | " << fixed(r.cpu_median) << " | " << fixed(r.cpu_max) << " | "
      << r.valid << "/" << r.runs << " | " << r.invalid << " | " << fixed(r.plan_length, 1) << " | "
      << fixed(r.geometric_checks, 1) << " (" << fixed(r.failed_checks, 1) << ") | "
      << fixed(r.relaxed_calls, 0) << " | " << fixed(r.peak_mb, 1) << " |\n";
  }
  for (const BatchRow& r : rows)
    if (!r.first_error.empty())
      s << "\n"
        << r.key << (r.scene_key.empty() ? "" : " (" + r.scene_key + ")") << ": " << r.first_error;
  if (std::any_of(rows.begin(), rows.end(),
                  [](const BatchRow& r) { return !r.first_error.empty(); }))
    s << "\n";
  return s.str();
}

std::string format_csv(const std::vector<BatchRow>& rows) {
  std::ostringstream s;
  s << "problem,scene,runs,solved,valid,invalid,mean_s,std_s,median_s,max_s,plan_length,"
       "module_calls,geometric_checks,failed_checks,peak_mb,cpu_mean_s,cpu_median_s,cpu_max_s,"
       "relaxed_calls\n";
  for (const BatchRow& r : rows)
    s << r.key << "," << r.scene_key << "," << r.runs << "," << r.solved << "," << r.valid << ","
      << r.invalid << "," << fixed(r.mean, 4) << "," << fixed(r.stddev, 4) << ","
      << fixed(r.median, 4) << "," << fixed(r.max, 4) << "," << fixed(r.plan_length, 2) << ","
      << fixed(r.module_calls, 2) << "," << fixed(r.geometric_checks, 2) << ","
      << fixed(r.failed_checks, 2) << "," << fixed(r.peak_mb, 1) << "," << fixed(r.cpu_mean, 4)
      << "," << fixed(r.cpu_median, 4) << "," << fixed(r.cpu_max, 4) << ","
      << fixed(r.relaxed_calls, 2) << "\n";
  return s.str();
}

std::string format_json(const std::vector<BatchRow>& rows, const std::vector<RunResult>& runs) {
  json j;
  json rs = json::array();
  for (const BatchRow& r : rows)
    rs.push_back({{"problem", r.problem},
                  {"scene", r.scene},
                  {"runs", r.runs},
                  {"solved", r.solved},
                  {"valid", r.valid},
                  {"invalid", r.invalid},
                  {"mean_seconds", r.mean},
                  {"std_seconds", r.stddev},
                  {"median_seconds", r.median},
                  {"max_seconds", r.max},
                  {"cpu_mean_seconds", r.cpu_mean},
                  {"cpu_median_seconds", r.cpu_median},
                  {"cpu_max_seconds", r.cpu_max},
                  {"relaxed_calls", r.relaxed_calls},
                  {"plan_length", r.plan_length},
                  {"module_calls", r.module_calls},
                  {"geometric_checks", r.geometric_checks},
                  {"failed_checks", r.failed_checks},
                  {"peak_mb", r.peak_mb},
                  {"first_error", r.first_error}});
  json all = json::array();
  for (const RunResult& r : runs)
    all.push_back({{"problem", r.problem},
                   {"scene", r.scene},
                   {"seed", r.seed},
                   {"exit_code", r.exit_code},
                   {"solved", r.solved},
                   {"valid", r.valid},
                   {"seconds", r.seconds},
                   {"cpu_seconds", r.cpu_seconds},
                   {"relaxed_calls", r.relaxed_calls},
                   {"search_seconds", r.search_seconds},
                   {"geometry_seconds", r.geometry_seconds},
                   {"plan_length", r.plan_length},
                   {"module_calls", r.module_calls},
                   {"geometric_checks", r.geometric_checks},
                   {"failed_checks", r.failed_checks},
                   {"peak_mb", r.peak_mb},
                   {"error", r.error}});
  j["problems"] = std::move(rs);
  j["runs"] = std::move(all);
  return j.dump(2);
}

}  // namespace attache::integrated
