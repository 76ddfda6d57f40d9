// The in-process world: messages between ranks keep their order per sender and tag, poll sees
// only what has arrived, and a rank that throws ends the others' waiting (no hang) with its own
// error rethrown.
#include <softgfx/distribute/thread_world.h>

#include <atomic>

#include <gtest/gtest.h>

#include <softgfx/util/error.h>

namespace softgfx::distribute {
namespace {

Bytes number(int v) {
  BytesWriter w;
  w.put<int>(v);
  return w.take();
}
int number_of(const Bytes& b) {
  BytesReader r(b);
  return r.get<int>();
}

TEST(ThreadWorld, MessagesArriveInOrderPerSenderAndTag) {
  std::vector<int> got;
  run_ranks(3, [&](Communicator& c) {
    EXPECT_EQ(c.size(), 3);
    if (c.rank() == 0) {
      // Tag 2 first, although tag 1 was sent first: tags are separate queues.
      got.push_back(number_of(c.receive(1, 2)));
      for (int i = 0; i < 3; ++i) got.push_back(number_of(c.receive(1, 1)));
      got.push_back(number_of(c.receive(2, 1)));
    } else if (c.rank() == 1) {
      for (int i = 0; i < 3; ++i) c.send(0, 1, number(10 + i));
      c.send(0, 2, number(99));
    } else {
      c.send(0, 1, number(20));
    }
  });
  EXPECT_EQ(got, (std::vector<int>{99, 10, 11, 12, 20}));
}

TEST(ThreadWorld, PollSeesOnlyArrivedMessagesAndCountsBytes) {
  run_ranks(2, [&](Communicator& c) {
    if (c.rank() == 0) {
      EXPECT_FALSE(c.poll(7).has_value());  // rank 1 sends only after our go
      c.send(1, 8, number(1));
      const Message m = c.receive_any(7);
      EXPECT_EQ(m.from, 1);
      EXPECT_EQ(number_of(m.data), 5);
      EXPECT_EQ(c.bytes_sent(), sizeof(int));
    } else {
      c.receive(0, 8);
      c.send(0, 7, number(5));
      c.send(0, 7, number(6));
      c.send(0, 7, number(7));
      EXPECT_EQ(c.bytes_sent(), 3 * sizeof(int));
    }
  });
}

TEST(ThreadWorld, AFailingRankEndsTheWaitingOfTheOthersWithItsError) {
  std::atomic<int> unblocked{0};
  try {
    run_ranks(4, [&](Communicator& c) {
      if (c.rank() == 2) fail("rank two cannot go on");
      try {
        c.receive(2, 1);  // never sent: only the abort ends this
      } catch (const Error&) {
        ++unblocked;
        throw;
      }
    });
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "rank two cannot go on");
  }
  EXPECT_EQ(unblocked.load(), 3);
}

TEST(Bytes, ReadingPastTheEndIsAnError) {
  BytesWriter w;
  w.put<std::uint16_t>(7);
  const Bytes b = w.take();
  BytesReader r(b);
  EXPECT_THROW(r.get<std::uint32_t>(), Error);
  BytesWriter v;
  v.put<std::uint64_t>(1u << 30);  // a vector's count with no elements after it
  const Bytes vb = v.take();
  BytesReader vr(vb);
  EXPECT_THROW(vr.get_vector<float>(), Error);
}

}  // namespace
}  // namespace softgfx::distribute
