#include "checkpoint/checkpoint_sink.hpp"

namespace df::checkpoint {

CheckpointSink::CheckpointSink(std::filesystem::path dir, CaseSource source, int keep,
                               std::function<void(const std::string&)> note)
    : dir_(std::move(dir)), source_(std::move(source)), keep_(keep), note_(std::move(note)) {
  std::filesystem::create_directories(dir_);
}

void CheckpointSink::write(const StateView& state) {
  const std::filesystem::path file = dir_ / file_name(state.step);
  checkpoint::write(file, state.snapshot(), source_);
  last_ = file;
  const auto all = list(dir_);
  for (std::size_t k = static_cast<std::size_t>(keep_); k < all.size(); ++k) std::filesystem::remove(all[k]);
  if (note_) note_(file.string());
}

}  // namespace df::checkpoint
