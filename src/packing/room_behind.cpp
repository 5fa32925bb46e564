#include "afpack/packing/room_behind.h"

namespace afpack {

Room_behind_front::Room_behind_front(const Domain_locator& loc, double cell, double threshold, std::size_t vmax)
    : m_field(std::make_unique<Clearance_field>(loc, cell)),
      m_threshold(threshold),
      m_block_level(room_block_level(*m_field, threshold)),
      m_vmax(vmax) {
  m_rooms = room_blocks(*m_field, m_block_level);  // the first round searches every block
}

Room_behind_front::~Room_behind_front() { stop(); }

void Room_behind_front::feed(const Particle_set& ps) {
  m_busy.store(true, std::memory_order_relaxed);
  {
    // The particles [0, n) are complete and stay where they are (poll() checked the
    // capacity); the lock orders their writes before the round's reads.
    std::lock_guard<std::mutex> lock(m_mutex);
    m_next = Obstacles{ps.verts.data(), ps.first.data(), ps.center.data(), ps.radius.data(), ps.count()};
    m_pending = true;
  }
  m_fed = ps.count();
  if (!m_thread.joinable()) m_thread = std::thread([this] { loop(); });
  m_wake.notify_one();
}

void Room_behind_front::loop() {
  for (;;) {
    Obstacles obs;
    {
      std::unique_lock<std::mutex> lock(m_mutex);
      m_wake.wait(lock, [&] { return m_pending || m_quit; });
      if (m_quit && (!m_pending || m_cancel.load())) return;  // finish() without cancel: the fed round still runs
      obs = m_next;
      m_pending = false;
    }
    m_field->update(obs);
    Room_search_control control;
    control.parallel = false;  // the other core is the packer's
    control.round = true;
    control.cancel = &m_cancel;
    long evals = 0;
    std::vector<Room> rooms = find_room(*m_field, m_threshold, &evals, &m_rooms, &control);
    m_evals += evals;
    if (!control.cancelled) {
      m_rooms = std::move(rooms);
      m_valid = true;
      ++m_rounds;
    }
    m_busy.store(false, std::memory_order_release);
  }
}

void Room_behind_front::stop(bool cancel) {
  m_active = false;
  if (!m_thread.joinable()) return;
  if (cancel) m_cancel.store(true);
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_quit = true;
  }
  m_wake.notify_one();
  m_thread.join();
}

std::unique_ptr<Clearance_field> Room_behind_front::finish(std::vector<Room>& rooms, bool& valid, bool cancel) {
  stop(cancel);
  rooms = std::move(m_rooms);
  valid = m_valid;
  return std::move(m_field);
}

}  // namespace afpack
