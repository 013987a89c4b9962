#include "core/skin/weights_job.h"

#include "core/skin/rig_binding.h"

#include <utility>

namespace rs {

WeightsJob::WeightsJob(const Mesh& mesh, Skeleton skeleton, WeightOptions options) {
    options.progress = [this, also = std::move(options.progress)](float f) {
        progress_ = f;
        if (also) also(f);
    };
    options.cancel = &cancel_;
    thread_ = std::thread([this, &mesh, skeleton = std::move(skeleton), options] {
        try {
            result_.weights = bind_skin(mesh, skeleton, options, &result_.report);
        } catch (const WeightsCancelled& e) {
            result_.error = e.what();
            result_.cancelled = true;
        } catch (const std::exception& e) {
            result_.error = e.what();
        }
        done_ = true;
    });
}

WeightsJob::~WeightsJob() {
    cancel_ = true;
    if (thread_.joinable()) thread_.join();
}

WeightsJob::Result WeightsJob::take() {
    if (thread_.joinable()) thread_.join();
    return std::exchange(result_, Result{});
}

}  // namespace rs
