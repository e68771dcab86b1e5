// A fixed-capacity FIFO of n-axis samples: buffer 3 of the paper's Fig. 28, between the planning
// task that fills it and the communication task that empties it one sample per period. Storage is
// allocated once; push and pop do not allocate.
#pragma once

#include <Eigen/Core>
#include <stdexcept>

namespace mrtsltp::planner {

class SampleFifo {
 public:
  SampleFifo(int axes, int capacity) : storage_(axes, capacity) {
    if (axes < 1 || capacity < 1)
      throw std::invalid_argument("SampleFifo needs axes >= 1 and capacity >= 1");
  }
  int capacity() const { return static_cast<int>(storage_.cols()); }
  int size() const { return size_; }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == capacity(); }

  // Throws std::logic_error when full (the producer must check).
  void push(const Eigen::Ref<const Eigen::VectorXd>& sample) {
    if (full()) throw std::logic_error("SampleFifo::push on a full FIFO");
    storage_.col((head_ + size_) % capacity()) = sample;
    ++size_;
  }
  // Throws std::logic_error when empty (the consumer must check: an underrun).
  void pop(Eigen::Ref<Eigen::VectorXd> out) {
    if (empty()) throw std::logic_error("SampleFifo::pop on an empty FIFO");
    out = storage_.col(head_);
    head_ = (head_ + 1) % capacity();
    --size_;
  }

 private:
  Eigen::MatrixXd storage_;
  int head_ = 0, size_ = 0;
};

}  // namespace mrtsltp::planner
