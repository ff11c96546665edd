package macs.ofai.learning.io.internal;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;

/**
 * The leader–follower batching at the heart of group commit: callers that arrive while a batch is
 * being committed queue up; the first caller to find no batch in progress takes every queued
 * entry (its own among them) as the next batch and commits it for all, while the others wait
 * until their entry has been committed. So one commit — one force of the device — serves every
 * caller that arrived during the previous one.
 *
 * <p>The commit action records the outcome on each entry (it must not throw for one entry's
 * sake). Thread-safe.
 *
 * @param <E> an entry: what one caller submits, and where its outcome is recorded
 */
final class Batches<E> {
    private final Consumer<List<E>> commit;
    private final List<Slot<E>> queue = new ArrayList<>();
    private boolean leading;

    private static final class Slot<E> {
        final E entry;
        boolean done;

        Slot(E entry) {
            this.entry = entry;
        }
    }

    /** Batches committed by {@code commit}. */
    Batches(Consumer<List<E>> commit) {
        this.commit = commit;
    }

    /**
     * Returns once {@code entry} has been committed, in this caller's batch or in another's. An
     * interrupt does not cut the wait short (the entry may already be in a batch); it is passed on.
     */
    void submit(E entry) {
        Slot<E> mine = new Slot<>(entry);
        List<Slot<E>> batch = null;
        boolean interrupted = false;
        synchronized (this) {
            queue.add(mine);
            while (!mine.done && batch == null) {
                if (!leading) {
                    leading = true;
                    batch = new ArrayList<>(queue);
                    queue.clear();
                } else {
                    try {
                        wait();
                    } catch (InterruptedException e) {
                        interrupted = true;
                    }
                }
            }
        }
        if (batch != null) {
            List<E> entries = new ArrayList<>(batch.size());
            for (Slot<E> s : batch) {
                entries.add(s.entry);
            }
            try {
                commit.accept(entries);
            } finally {
                synchronized (this) {
                    leading = false;
                    for (Slot<E> s : batch) {
                        s.done = true;
                    }
                    notifyAll();
                }
            }
        }
        if (interrupted) {
            Thread.currentThread().interrupt();
        }
    }
}
