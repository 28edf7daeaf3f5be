#pragma once

#include <string_view>

namespace wltcl::core {

// The one way long-running core work talks to its caller: it reports how far it is and asks
// whether it should stop. The GUI adapts this to a progress bar with a Cancel button; the CLI
// and the tests pass NullProgress. Implementations must be thread-safe, because stages may
// report from worker threads.
class Progress {
public:
    virtual ~Progress() = default;
    // fraction in [0, 1] of the whole job; stage names a step a user recognises.
    virtual void report(double fraction, std::string_view stage) = 0;
    virtual bool cancelRequested() const = 0;
};

class NullProgress final : public Progress {
public:
    void report(double, std::string_view) override {}
    bool cancelRequested() const override { return false; }
};

// One stage's share of a longer job's bar: the stage reports 0..1, the job's bar moves from
// `offset` to `offset + scale`. Cancel requests pass through.
class ProgressShare final : public Progress {
public:
    ProgressShare(Progress& job, double offset, double scale) : job_(job), offset_(offset), scale_(scale) {}
    void report(double fraction, std::string_view stage) override { job_.report(offset_ + scale_ * fraction, stage); }
    bool cancelRequested() const override { return job_.cancelRequested(); }

private:
    Progress& job_;
    double offset_, scale_;
};

// Thrown by core stages that notice cancelRequested(); callers treat it as a clean stop, not a
// failure.
struct Cancelled {};

inline void throwIfCancelled(const Progress& progress) {
    if (progress.cancelRequested()) throw Cancelled{};
}

}  // namespace wltcl::core
