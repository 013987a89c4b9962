// Skin weights computed off the caller's thread: the editor starts one after each build and
// keeps drawing, with a progress bar and a Cancel button. A small job over bind_skin: it
// starts in its constructor, reports progress, can be cancelled, and hands over its result
// once done. Destroying it cancels it and waits for the thread.
#pragma once
#include "core/rig/skeleton.h"
#include "core/skin/skin_weights.h"

#include <atomic>
#include <optional>
#include <string>
#include <thread>

namespace rs {

class WeightsJob {
public:
    struct Result {
        std::optional<SkinWeights> weights;  // bone index = joint index; empty on error or cancel
        WeightReport report;
        std::string error;                   // "" on success; WeightsCancelled's text when cancelled
        bool cancelled = false;
    };

    // Starts bind_skin(mesh, skeleton, options) on a new thread. options.cancel is the job's
    // own; options.progress, if set, is called too (from the worker threads). `mesh` must
    // outlive the job; the skeleton is copied.
    WeightsJob(const Mesh& mesh, Skeleton skeleton, WeightOptions options = {});
    ~WeightsJob();
    WeightsJob(const WeightsJob&) = delete;
    WeightsJob& operator=(const WeightsJob&) = delete;

    float progress() const { return progress_.load(); }  // 0..1
    void cancel() { cancel_ = true; }                   // the thread stops at its next check
    bool done() const { return done_.load(); }
    // Waits for the thread and hands over the result (once; later calls give an empty one).
    Result take();

private:
    std::atomic<float> progress_{0.0f};
    std::atomic<bool> cancel_{false}, done_{false};
    Result result_;
    std::thread thread_;  // last: starts after the members it writes exist
};

}  // namespace rs
