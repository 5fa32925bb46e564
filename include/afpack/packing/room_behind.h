// The completeness pass's room search, run behind the front on the core the packer
// leaves idle (issue 8: the "no room left" proof cost +25-40 % at 1 M particles).
//
// Why the result is the same as one search at the end. The clearance g only falls as
// particles are added, and a cell's bound is a true bound, so a cell that a round over
// the first n particles pruned holds no room for any later set. A search reports the
// cells whose centre has g >= threshold without refining them; restarted from those
// cells, the next search refines each one exactly as the search from the root would (a
// cell with room at the end had room in every earlier round, so it is one of those cells
// or below one). By induction over the rounds, the last search reports the same cells as
// a search of the same squares from scratch. The rounds search the blocks
// (room_blocks: squares a few dozen particles wide) rather than the root, because a
// square whose centre is still empty is reported unrefined: from the root, nothing would
// be refined until the domain's centre filled. At the end the levels above the blocks
// are searched by the usual rules and each block reached is replaced by its rounds'
// rooms: the same rooms, sorted the same way, as the search from the root, however many
// rounds the background thread got through. Outputs do not depend on the timing.
#pragma once
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "afpack/packing/packing.h"
#include "afpack/stats/empty_disc.h"

namespace afpack {

class Room_behind_front {
 public:
  /// cell: the clearance field's grid side; threshold: the room radius; vmax: the most
  /// vertices one particle can have (the particle arrays must not move while a round
  /// reads them: the rounds stop before a push could reallocate).
  Room_behind_front(const Domain_locator& loc, double cell, double threshold, std::size_t vmax);
  ~Room_behind_front();
  Room_behind_front(const Room_behind_front&) = delete;
  Room_behind_front& operator=(const Room_behind_front&) = delete;

  /// The packer calls this after each particle it adds (cheap unless a round is due).
  void poll(const Particle_set& ps) {
    if (!m_active) return;
    if (ps.verts.capacity() - ps.verts.size() < m_vmax || ps.center.capacity() == ps.center.size() ||
        ps.first.capacity() == ps.first.size() || ps.radius.capacity() == ps.radius.size()) {
      stop();  // the next push might move the arrays
      return;
    }
    if (ps.count() >= m_fed + batch && !m_busy.load(std::memory_order_acquire)) feed(ps);
  }
  /// Ends the background rounds, letting the one in flight complete (its work is the
  /// search's) unless `cancel`. Returns the field over the particles fed so far, and in
  /// `rooms` the room cells of the last complete round; `valid` is false when no round
  /// completed (then search from the root).
  std::unique_ptr<Clearance_field> finish(std::vector<Room>& rooms, bool& valid, bool cancel = false);
  /// The control for the search at the end that restarts from those rooms.
  Room_search_control final_control() const {
    Room_search_control c;
    c.block_level = m_block_level;
    return c;
  }
  long rounds() const { return m_rounds; }
  long evaluations() const { return m_evals; }

  static constexpr std::size_t batch = 1024;  ///< particles between rounds, at least

 private:
  void feed(const Particle_set& ps);
  void stop(bool cancel = true);
  void loop();
  std::unique_ptr<Clearance_field> m_field;
  double m_threshold;
  int m_block_level;
  std::size_t m_vmax;
  bool m_active = true;
  std::size_t m_fed = 0;
  std::mutex m_mutex;
  std::condition_variable m_wake;
  Obstacles m_next;  // guarded by m_mutex: the particles of the next round
  bool m_pending = false, m_quit = false;
  std::atomic<bool> m_busy{false}, m_cancel{false};
  std::vector<Room> m_rooms;  // the last complete round's (the background thread's until joined)
  bool m_valid = false;
  long m_rounds = 0, m_evals = 0;
  std::thread m_thread;
};

}  // namespace afpack
