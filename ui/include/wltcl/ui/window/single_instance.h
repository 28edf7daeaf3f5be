#pragma once

#include <QLockFile>
#include <QString>

#include <memory>

namespace wltcl::ui {

// One operator application per PC: two would both drive the platform and both write the
// robot's result block. The claim is a lock file in the data folder; a lock left by a process
// that died is taken over (QLockFile checks whether its owner still runs).
class SingleInstance {
public:
    // Claims the lock at `path`; when another process holds it, claimed() is false and
    // problem() says which one.
    explicit SingleInstance(const QString& path);

    bool claimed() const { return claimed_; }
    const QString& problem() const { return problem_; }

private:
    std::unique_ptr<QLockFile> lock_;
    bool claimed_ = false;
    QString problem_;
};

}  // namespace wltcl::ui
