// End-to-end benchmark (issue 12), run by hand, never by ctest:
//   build/tools/bench_cli [runs=3] [scene=data/bench_box_1m.json] [afpack=build/afpack]
// Runs `afpack pack SCENE --out DIR --quiet` in a child process `runs` times and prints
// the wall time, the packing and verification times from report.json, and the child's
// peak RSS (wait4's ru_maxrss) per particle, against issue 12's targets (6 s, 400 B).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const std::string scene = argc > 2 ? argv[2] : "data/bench_box_1m.json";
  const std::string afpack = argc > 3 ? argv[3] : "build/afpack";
  const std::string out = "/tmp/afpack_bench_cli." + std::to_string(getpid());
  std::printf("%s pack %s (%d runs)\n\n", afpack.c_str(), scene.c_str(), runs);
  std::printf("| run | particles | wall (s) | packing (s) | verification (s) | largest empty disc (s) | peak RSS (MB) | B/particle |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  double best = 1e300;
  for (int r = 1; r <= runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid == 0) {
      if (!std::freopen("/dev/null", "w", stdout)) _exit(126);  // its summary: the table has it
      execl(afpack.c_str(), afpack.c_str(), "pack", scene.c_str(), "--out", out.c_str(), "--quiet", (char*)nullptr);
      _exit(127);
    }
    int status = 0;
    rusage ru{};
    wait4(pid, &status, 0, &ru);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!WIFEXITED(status) || (WEXITSTATUS(status) != 0 && WEXITSTATUS(status) != 1)) {
      std::fprintf(stderr, "bench_cli: %s failed (status %d)\n", afpack.c_str(), status);
      return 1;
    }
    std::ifstream f(out + "/report.json");
    const nlohmann::json j = nlohmann::json::parse(f);
    const double n = j.at("particles").get<double>();
    const double rss = static_cast<double>(ru.ru_maxrss) * 1024;
    std::printf("| %d | %.0f | %.2f | %.2f | %.2f | %.2f | %.0f | %.0f |\n", r, n, wall, j.at("time_s").get<double>(),
                j.at("verify_time_s").get<double>(), j.at("largest_empty_disc").at("time_s").get<double>(), rss / 1e6,
                rss / n);
    std::fflush(stdout);
    best = std::min(best, wall);
  }
  std::printf("\nbest wall time %.2f s (target <= 6 s, issue 12; 13.6 s when filed)\n", best);
  std::system(("rm -rf " + out).c_str());
  return 0;
}
