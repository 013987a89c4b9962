// The loaders under a deterministic mutation fuzzer: every mutated input is either read or
// refused with one InputError line that starts with the file's name; nothing crashes (the
// sanitizer build turns any memory error or undefined behaviour into a failure), nothing throws
// another type, and no case runs past the hang limit (a watchdog aborts, naming the case).
// RIGSTUDIO_FUZZ_CASES and RIGSTUDIO_FUZZ_SEED (scripts/fuzz.sh) set a longer campaign.
#include "core/base/input_error.h"
#include "fuzz/fuzz_targets.h"
#include "fuzz/mutate.h"
#include "support/test_support.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <thread>

using namespace rs;
using namespace rs::fuzz;

namespace {

using Clock = std::chrono::steady_clock;

constexpr uint64_t kDefaultCases = 20000;
constexpr uint64_t kDefaultSeed = 16;  // issue #16
// Not a speed limit: a case still running after this long is a hang. Cases take milliseconds.
constexpr auto kHangLimit = std::chrono::seconds(10);

uint64_t env_number(const char* name, uint64_t fallback) {
    const char* v = std::getenv(name);
    return v && *v ? std::strtoull(v, nullptr, 10) : fallback;
}

// Aborts the process when one case takes longer than kHangLimit, after saving its input.
class Watchdog {
public:
    Watchdog() : thread_([this] { run(); }) {}
    ~Watchdog() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stop_ = true;
        }
        wake_.notify_all();
        thread_.join();
    }
    void start(const std::string& description, const std::string& input_path) {
        std::lock_guard<std::mutex> lock(mutex_);
        description_ = description, input_path_ = input_path, deadline_ = Clock::now() + kHangLimit, armed_ = true;
        wake_.notify_all();
    }
    void stop() {
        std::lock_guard<std::mutex> lock(mutex_);
        armed_ = false;
    }

private:
    void run() {
        std::unique_lock<std::mutex> lock(mutex_);
        while (!stop_) {
            if (armed_ && Clock::now() > deadline_) {
                std::cerr << "fuzz: HANG (over " << kHangLimit.count() << " s): " << description_ << "; input kept in " << input_path_ << "\n";
                std::abort();
            }
            wake_.wait_for(lock, std::chrono::milliseconds(200));
        }
    }
    std::mutex mutex_;
    std::condition_variable wake_;
    bool stop_ = false, armed_ = false;
    Clock::time_point deadline_;
    std::string description_, input_path_;
    std::thread thread_;
};

struct Tally {
    uint64_t read = 0, refused = 0;
};

}  // namespace

TEST(FuzzLoaders, TheSeedsThemselvesAreRead) {
    // A corpus of valid files: a mutation starts from something every loader accepts.
    const FuzzContext context = make_context();
    const std::string dir = test::temp_dir();
    const std::map<std::string, size_t> expected_items = {
        {"cube.obj", 8}, {"cube.ply", 8}, {"cube_le.ply", 8}, {"cube_be.ply", 8}, {"cube.off", 8}, {"cube.stl", 8},
        {"cube_bin.stl", 8}, {"tetra.glb", 4}, {"tetra.gltf", 4},
        {"quad.fbx", 4}, {"quad_bin.fbx", 4}, {"quad.dae", 4}, {"seed.skel.json", 3}, {"seed.weights.json", 4},
        {"seed.widgets.json", context.widgets.widgets.size()}, {"seed.pose.json", context.rig.controls.size()}};
    for (const Seed& seed : make_seeds(context)) {
        SCOPED_TRACE(seed.file);
        test::write_file(dir + "/" + seed.file, seed.bytes);
        const ReadSummary r = read_input(dir + "/" + seed.file, seed.target, context);
        if (expected_items.count(seed.file)) EXPECT_EQ(r.items, expected_items.at(seed.file));
        else EXPECT_GT(r.items, 0u);
    }
}

TEST(FuzzLoaders, EveryMutationIsReadOrRefusedInOneLine) {
    const uint64_t cases = env_number("RIGSTUDIO_FUZZ_CASES", kDefaultCases);
    const uint64_t seed = env_number("RIGSTUDIO_FUZZ_SEED", kDefaultSeed);
    const FuzzContext context = make_context();
    const std::vector<Seed> seeds = make_seeds(context);
    const std::string dir = test::temp_dir();
    std::map<std::string, Tally> tally;  // per seed file
    uint64_t failures = 0;
    double slowest_ms = 0.0;
    std::string slowest;
    const auto started = Clock::now();
    Watchdog watchdog;
    for (uint64_t i = 0; i < cases && failures < 10; ++i) {
        const Seed& s = seeds[i % seeds.size()];
        const Mutation m = mutate(s.bytes, s.is_json, seed * 1000003u + i);
        const std::string path = dir + "/case_" + s.file;
        test::write_file(path, m.bytes);
        const std::string description = "case " + std::to_string(i) + " (seed " + std::to_string(seed) + ", " + s.file + ": " + m.what + ")";
        watchdog.start(description, path);
        const auto t0 = Clock::now();
        const auto fail = [&](const std::string& problem) {
            const std::string kept = "fuzz_failure_" + std::to_string(i) + "_" + s.file;  // in the working directory
            test::write_file(kept, m.bytes);
            ADD_FAILURE() << description << ": " << problem << " (input kept in " << kept << ")";
            ++failures;
        };
        try {
            read_input(path, s.target, context);
            ++tally[s.file].read;
        } catch (const InputError& e) {
            const std::string msg = e.what();
            ++tally[s.file].refused;
            if (msg.rfind(path + ": ", 0) != 0 || msg.find('\n') != std::string::npos || msg.size() > 600)
                fail("the refusal is not one line starting with the file: " + msg.substr(0, 800));
        } catch (const std::exception& e) {
            fail(std::string("threw ") + typeid(e).name() + ": " + e.what());
        }
        watchdog.stop();
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        if (ms > slowest_ms) slowest_ms = ms, slowest = description;
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
    uint64_t total = 0;
    for (const auto& [file, t] : tally) {
        std::cout << "fuzz: " << file << ": " << t.read << " read, " << t.refused << " refused\n";
        total += t.read + t.refused;
    }
    std::cout << "fuzz: " << total << " cases (seed " << seed << ") in " << seconds << " s; slowest " << slowest_ms << " ms: " << slowest << "\n";
    EXPECT_EQ(failures, 0u);
    if (failures == 0) {
        EXPECT_EQ(total, cases);
    }
    // Every seed was mutated, and the mutations both keep some files readable and break others:
    // a fuzzer whose every case is refused at the first byte tests nothing.
    for (const Seed& s : seeds) {
        EXPECT_GT(tally[s.file].refused, 0u) << s.file;
        if (cases >= 2000) {
            EXPECT_GT(tally[s.file].read, 0u) << s.file;
        }
    }
}
