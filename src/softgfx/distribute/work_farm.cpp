// The farm's protocol, under two tags: a worker's request carries the item it finished (−1 on
// its first request) and the result; rank 0's answer is the next item, or −1 for "stop".
#include <softgfx/distribute/work_farm.h>

#include <chrono>
#include <cstdint>

#include <softgfx/util/error.h>

namespace softgfx::distribute {
namespace {

constexpr int kRequestTag = 201, kItemTag = 202, kReadyTag = 203, kVerdictTag = 204;

Bytes item_message(std::int32_t item) {
  BytesWriter w;
  w.put(item);
  return w.take();
}

}  // namespace

void run_farm(Communicator& comm, int count, const std::function<Bytes(int)>& work,
              const std::function<void(int, Bytes)>& sink, FarmStats* stats) {
  using FarmClock = std::chrono::steady_clock;
  FarmStats st;
  auto timed_work = [&](int item) {
    const FarmClock::time_point t0 = FarmClock::now();
    Bytes result = work(item);
    st.work_ms += std::chrono::duration<double, std::milli>(FarmClock::now() - t0).count();
    ++st.items;
    return result;
  };
  if (comm.rank() != 0) {
    BytesWriter first;
    first.put<std::int32_t>(-1);
    comm.send(0, kRequestTag, first.take());
    for (;;) {
      const Bytes answer = comm.receive(0, kItemTag);
      BytesReader r(answer);
      const auto item = r.get<std::int32_t>();
      if (item < 0) break;
      if (item >= count) fail("rank 0 dealt an item out of range");
      BytesWriter w;
      w.put<std::int32_t>(item);
      const Bytes result = timed_work(item);
      w.put_span(std::span<const std::byte>(result));
      comm.send(0, kRequestTag, w.take());
    }
  } else {
    int next = 0, working = comm.size() - 1;  // workers not yet told to stop
    auto answer = [&](const Message& m) {
      BytesReader r(m.data);
      const auto done = r.get<std::int32_t>();
      if (done >= count) fail("rank " + std::to_string(m.from) + " returned an item out of range");
      if (done >= 0) sink(done, r.get_vector<std::byte>());
      if (next < count) {
        comm.send(m.from, kItemTag, item_message(next++));
      } else {
        comm.send(m.from, kItemTag, item_message(-1));
        --working;
      }
    };
    while (working > 0 || next < count) {
      if (std::optional<Message> m = comm.poll(kRequestTag)) {
        answer(*m);
      } else if (next < count) {
        const int item = next++;
        sink(item, timed_work(item));
      } else {
        answer(comm.receive_any(kRequestTag));
      }
    }
  }
  if (stats) *stats = st;
}

std::optional<RankFailure> agree_ready(Communicator& comm, const std::optional<RankFailure>& mine,
                                       std::uint64_t fingerprint) {
  auto put_failure = [](BytesWriter& w, const std::optional<RankFailure>& f) {
    w.put<std::int32_t>(f ? f->rank : -1);
    w.put<std::int32_t>(f ? f->exit_status : 0);
    const std::string text = f ? f->message : std::string();
    w.put_span(std::span<const char>(text.data(), text.size()));
  };
  auto get_failure = [](BytesReader& r) -> std::optional<RankFailure> {
    RankFailure f;
    f.rank = r.get<std::int32_t>();
    f.exit_status = r.get<std::int32_t>();
    const std::vector<char> text = r.get_vector<char>();
    f.message.assign(text.begin(), text.end());
    if (f.rank < 0) return std::nullopt;
    return f;
  };
  if (comm.rank() != 0) {
    BytesWriter w;
    w.put(fingerprint);
    put_failure(w, mine);
    comm.send(0, kReadyTag, w.take());
    const Bytes verdict = comm.receive(0, kVerdictTag);
    BytesReader r(verdict);
    return get_failure(r);
  }
  std::optional<RankFailure> first = mine;
  for (int rank = 1; rank < comm.size(); ++rank) {
    const Bytes b = comm.receive(rank, kReadyTag);
    BytesReader r(b);
    const auto theirs = r.get<std::uint64_t>();
    std::optional<RankFailure> f = get_failure(r);
    if (!f && theirs != fingerprint)
      f = RankFailure{rank, "started with other arguments than rank 0", 2};
    if (f && !first) first = f;
  }
  BytesWriter w;
  put_failure(w, first);
  const Bytes verdict = w.take();
  for (int rank = 1; rank < comm.size(); ++rank) comm.send(rank, kVerdictTag, verdict);
  return first;
}

}  // namespace softgfx::distribute
