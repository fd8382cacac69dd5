// Output sink that writes checkpoints of the solver into <run>/checkpoints/ when its
// trigger fires (every N steps, every T seconds of wall time, and at the end or a
// stop), keeping the newest `keep`. The state comes from the view's snapshot().
#pragma once

#include "checkpoint/checkpoint_file.hpp"
#include "run/driver.hpp"

#include <filesystem>
#include <functional>

namespace df::checkpoint {

class CheckpointSink final : public OutputSink {
 public:
  CheckpointSink(std::filesystem::path dir, CaseSource source, int keep, std::function<void(const std::string&)> note);
  std::string name() const override { return "checkpoint"; }
  void write(const StateView& state) override;

  const std::filesystem::path& last() const { return last_; }

 private:
  std::filesystem::path dir_;
  CaseSource source_;
  int keep_;
  std::function<void(const std::string&)> note_;
  std::filesystem::path last_;
};

}  // namespace df::checkpoint
