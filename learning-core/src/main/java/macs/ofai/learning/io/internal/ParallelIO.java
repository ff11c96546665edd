package macs.ofai.learning.io.internal;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * Runs storage work on many items with a few threads: the reading of thousands of TrajectorySets is
 * CPU-bound parsing, their writing waits on the device (forcing files), so both gain from threads.
 * Results keep the items' order; of several failures the one of the first item is thrown, so
 * errors are deterministic.
 */
public final class ParallelIO {
    private ParallelIO() {
    }

    /** Work on one item that may fail with an I/O error. */
    @FunctionalInterface
    public interface Task<A, B> {
        B apply(A item) throws IOException;
    }

    /** The number of threads for CPU-bound reading: the available processors. */
    public static int readThreads() {
        return Math.max(1, Runtime.getRuntime().availableProcessors());
    }

    /**
     * The number of threads for writing that forces files: 16 unless the system property
     * {@code macs.storage.writeThreads} says otherwise. They mostly wait for the device, and
     * concurrent forces share the file system's journal commits.
     */
    public static int writeThreads() {
        return Math.max(1, Integer.getInteger("macs.storage.writeThreads", 16));
    }

    /**
     * The number of forces issued at once by {@link Forces}: 256 (the most the JDK's virtual-thread
     * scheduler compensates for by default) unless the system property
     * {@code macs.storage.forceThreads} says otherwise. A force mostly waits for the device's
     * cache flush, and forces waiting together are served by one flush: forcing the 34,000 new
     * folders of a 2,000-set module took 2.2 s at 256 at once against 4.3 s at 16 (loaded machine).
     */
    public static int forceThreads() {
        return Math.max(1, Integer.getInteger("macs.storage.forceThreads", 256));
    }

    /** Work on one item that may fail with an I/O error and returns nothing. */
    @FunctionalInterface
    public interface Action<A> {
        void accept(A item) throws IOException;
    }

    /**
     * Applies {@code action} to every item, up to {@code limit} at once, each on its own virtual
     * thread: for work that blocks in the kernel (forcing files), where a thread per waiting call
     * is what lets the calls wait together. Returns when all are done.
     *
     * @throws IOException the failure of the first failing item in the items' order (every item
     *                     is still attempted, so that none is left half-done behind the caller)
     */
    public static <A> void forEachBlocking(List<A> items, Action<A> action, int limit) throws IOException {
        if (items.isEmpty()) {
            return;
        }
        if (items.size() == 1 || limit <= 1) {
            for (A a : items) {
                action.accept(a);
            }
            return;
        }
        java.util.concurrent.Semaphore slots = new java.util.concurrent.Semaphore(limit);
        List<Future<?>> futures = new ArrayList<>(items.size());
        try (ExecutorService pool = Executors.newVirtualThreadPerTaskExecutor()) {
            for (A a : items) {
                try {
                    slots.acquire();
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    throw new java.io.InterruptedIOException("interrupted while storing");
                }
                futures.add(pool.submit(() -> {
                    try {
                        action.accept(a);
                    } catch (IOException e) {
                        throw new UncheckedIOException(e);
                    } finally {
                        slots.release();
                    }
                    return null;
                }));
            }
        }
        for (Future<?> f : futures) {
            try {
                f.get();
            } catch (ExecutionException e) {
                rethrow(e.getCause());
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new java.io.InterruptedIOException("interrupted while storing");
            }
        }
    }

    /**
     * Throws {@code c}, the failure of a task run on another thread, as what it was: an I/O error
     * (also one wrapped in an {@link UncheckedIOException}), an unchecked exception or an error;
     * anything else wrapped in an IOException.
     */
    public static void rethrow(Throwable c) throws IOException {
        if (c instanceof UncheckedIOException u) {
            throw u.getCause();
        }
        if (c instanceof IOException io) {
            throw io;
        }
        if (c instanceof RuntimeException r) {
            throw r;
        }
        if (c instanceof Error err) {
            throw err;
        }
        throw new IOException(c);
    }

    /**
     * {@code task} applied to every item, in the items' order, with up to {@code threads} threads.
     *
     * @throws IOException the failure of the first failing item (the others are cancelled)
     */
    public static <A, B> List<B> map(List<A> items, Task<A, B> task, int threads) throws IOException {
        int n = items.size();
        List<B> out = new ArrayList<>(n);
        if (n <= 1 || threads <= 1) {
            for (A a : items) {
                out.add(task.apply(a));
            }
            return out;
        }
        AtomicInteger counter = new AtomicInteger();
        ExecutorService pool = Executors.newFixedThreadPool(Math.min(threads, n), r -> {
            Thread t = new Thread(r, "macs-storage-" + counter.incrementAndGet());
            t.setDaemon(true);
            return t;
        });
        try {
            List<Future<B>> futures = new ArrayList<>(n);
            for (A a : items) {
                futures.add(pool.submit(() -> {
                    try {
                        return task.apply(a);
                    } catch (IOException e) {
                        throw new UncheckedIOException(e);
                    }
                }));
            }
            for (Future<B> f : futures) {
                try {
                    out.add(f.get());
                } catch (ExecutionException e) {
                    futures.forEach(x -> x.cancel(false));
                    rethrow(e.getCause());
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    futures.forEach(x -> x.cancel(true));
                    throw new java.io.InterruptedIOException("interrupted while storing");
                }
            }
            return out;
        } finally {
            // Waits for tasks still running, so a caller cleaning up after a failure races no one.
            pool.close();
        }
    }
}
