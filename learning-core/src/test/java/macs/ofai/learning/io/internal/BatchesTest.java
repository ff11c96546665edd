package macs.ofai.learning.io.internal;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Collections;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;

import org.junit.jupiter.api.Test;

/**
 * The leader–follower batching of group commit: every entry committed once and before its caller
 * returns; the callers that arrive while a batch is committed share the next one.
 */
class BatchesTest {

    /** An entry that records whether its batch was committed. */
    static final class Entry {
        final int id;
        volatile boolean committed;

        Entry(int id) {
            this.id = id;
        }
    }

    @Test
    void entriesSubmittedWhileABatchIsCommittedShareTheNextBatch() throws Exception {
        CountDownLatch inCommit = new CountDownLatch(1);
        CountDownLatch release = new CountDownLatch(1);
        List<List<Integer>> batches = Collections.synchronizedList(new ArrayList<>());
        Batches<Entry> b = new Batches<>(batch -> {
            List<Integer> ids = new ArrayList<>();
            for (Entry e : batch) {
                ids.add(e.id);
            }
            batches.add(ids);
            if (ids.contains(1)) {
                inCommit.countDown();
                try {
                    release.await(10, TimeUnit.SECONDS);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
            for (Entry e : batch) {
                e.committed = true;
            }
        });
        Entry first = new Entry(1);
        Thread leader = Thread.ofPlatform().start(() -> b.submit(first));
        assertTrue(inCommit.await(10, TimeUnit.SECONDS));
        Entry second = new Entry(2);
        Thread waiter2 = Thread.ofPlatform().start(() -> b.submit(second));
        awaitWaiting(waiter2);
        Entry third = new Entry(3);
        Thread waiter3 = Thread.ofPlatform().start(() -> b.submit(third));
        awaitWaiting(waiter3);
        assertEquals(List.of(List.of(1)), batches, "nothing else committed while the leader commits");
        assertFalse(second.committed || third.committed);
        release.countDown();
        leader.join(10_000);
        waiter2.join(10_000);
        waiter3.join(10_000);
        assertFalse(leader.isAlive() || waiter2.isAlive() || waiter3.isAlive());
        assertTrue(first.committed && second.committed && third.committed);
        assertEquals(2, batches.size(), "2 and 3 share the batch after 1: " + batches);
        assertEquals(Set.of(2, 3), new HashSet<>(batches.get(1)));
    }

    /** Waits until {@code t} waits (for the batch in progress). */
    private static void awaitWaiting(Thread t) throws InterruptedException {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
        while (t.getState() != Thread.State.WAITING && System.nanoTime() < end) {
            Thread.sleep(1);
        }
        assertEquals(Thread.State.WAITING, t.getState());
    }

    @Test
    void concurrentCallersHaveEveryEntryCommittedOnceBeforeTheyReturn() throws Exception {
        Set<Integer> seen = Collections.synchronizedSet(new HashSet<>());
        AtomicInteger twice = new AtomicInteger();
        Batches<Entry> b = new Batches<>(batch -> {
            for (Entry e : batch) {
                if (!seen.add(e.id)) {
                    twice.incrementAndGet();
                }
                e.committed = true;
            }
        });
        int threads = 8;
        int each = 500;
        AtomicInteger notCommitted = new AtomicInteger();
        List<Thread> ts = new ArrayList<>();
        for (int w = 0; w < threads; w++) {
            int base = w * each;
            ts.add(Thread.ofPlatform().start(() -> {
                for (int k = 0; k < each; k++) {
                    Entry e = new Entry(base + k);
                    b.submit(e);
                    if (!e.committed) {
                        notCommitted.incrementAndGet();
                    }
                }
            }));
        }
        for (Thread t : ts) {
            t.join(60_000);
        }
        assertEquals(threads * each, seen.size());
        assertEquals(0, twice.get(), "entries committed twice");
        assertEquals(0, notCommitted.get(), "callers returned before their entry was committed");
    }
}
