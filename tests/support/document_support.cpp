#include "support/document_support.h"

#include "core/project/scene.h"

#include <gtest/gtest.h>

namespace rs::test {

std::unique_ptr<Document> rigged_sample(const std::string& sample) {
    auto d = std::make_unique<Document>();
    EXPECT_TRUE(d->open(bundled_sample(sample))) << d->status();
    EXPECT_TRUE(d->build_rig()) << d->status();
    d->stop_weights();
    return d;
}

}  // namespace rs::test
