package macs.ofai.learning.modules.management;

import java.net.InetAddress;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.function.Supplier;

import org.slf4j.Logger;

/**
 * Refusals logged with a rate limit: per peer address and kind of refusal (no certificate, another
 * CA, a timeout, too many at once, …) at most one line every {@value #INTERVAL_MILLIS} ms. The
 * first refusal of a quiet peer is logged at once; the ones that follow within the interval are
 * counted, and when the interval is over the last of them is logged with the count ("and 37 more
 * such refusals ... not logged one by one"). So every refusal shows in the log within an interval,
 * and a stranger that opens connections as fast as it can costs a few lines a minute per kind,
 * not megabytes.
 */
final class RefusalLog implements AutoCloseable {
    /** The interval of one logged line per peer and kind. */
    static final long INTERVAL_MILLIS = 10_000;
    /** Peers and kinds remembered at most; beyond, the oldest are forgotten (the counts are a courtesy). */
    private static final int MAX_KEYS = 4096;
    private static final ScheduledExecutorService FLUSH = Executors.newSingleThreadScheduledExecutor(r -> {
        Thread t = new Thread(r, "refusal log");
        t.setDaemon(true);
        return t;
    });

    private record Key(InetAddress peer, String kind) {
    }

    /** One peer and kind: when a line was last logged, how many refusals since, the last one's line. */
    private static final class State {
        long logged;
        long suppressed;
        String last;
    }

    private final Logger log;
    private final Map<Key, State> keys = new ConcurrentHashMap<>();
    private final java.util.concurrent.ScheduledFuture<?> flushing;

    RefusalLog(Logger log) {
        this.log = log;
        flushing = FLUSH.scheduleWithFixedDelay(this::flush, INTERVAL_MILLIS, INTERVAL_MILLIS / 5, TimeUnit.MILLISECONDS);
    }

    /**
     * Logs what is counted and not yet logged, and ends the periodic flush (the owner's server
     * socket closed: nothing more will be refused here).
     */
    @Override
    public void close() {
        if (flushing.cancel(false)) {
            for (State s : keys.values()) {
                synchronized (s) {
                    s.logged = 0; // every interval counts as over
                }
            }
            flush();
            keys.clear();
        }
    }

    /** Whether the periodic flush still runs (for tests). */
    boolean flushing() {
        return !flushing.isDone();
    }

    /**
     * Logs (or counts) that a connection from {@code peer} was refused for a reason of {@code kind};
     * {@code line} is made only when it may be logged.
     */
    void refused(InetAddress peer, String kind, Supplier<String> line) {
        long now = System.currentTimeMillis();
        if (keys.size() > MAX_KEYS) {
            flush();
            keys.clear();
        }
        State s = keys.computeIfAbsent(new Key(peer, kind), k -> new State());
        String text = null;
        synchronized (s) {
            if (now - s.logged < INTERVAL_MILLIS) {
                s.suppressed++;
                s.last = line.get();
                return;
            }
            s.logged = now;
            text = line.get();
        }
        log.warn(text);
    }

    /** Logs the refusals counted in intervals that are over. */
    private void flush() {
        long now = System.currentTimeMillis();
        for (Map.Entry<Key, State> e : keys.entrySet()) {
            State s = e.getValue();
            String text = null;
            synchronized (s) {
                if (s.suppressed > 0 && now - s.logged >= INTERVAL_MILLIS) {
                    text = s.last + (s.suppressed > 1 ? " (and " + (s.suppressed - 1) + " more such refusals from "
                            + e.getKey().peer().getHostAddress() + " in the " + INTERVAL_MILLIS / 1000
                            + " s before, not logged one by one)" : "");
                    s.suppressed = 0;
                    s.last = null;
                    s.logged = now;
                } else if (s.suppressed == 0 && now - s.logged > 6 * INTERVAL_MILLIS) {
                    keys.remove(e.getKey(), s);
                }
            }
            if (text != null) {
                log.warn(text);
            }
        }
    }
}
