package macs.ofai.tools;

import java.time.Duration;
import java.util.Objects;
import java.util.function.LongSupplier;

import org.slf4j.Logger;

/**
 * Says that a peer (a module being followed, the ESGM, the ApplicationSpacesModule) cannot be
 * reached: once when the outage begins, then again at growing intervals while it lasts (after
 * 30 s, 1, 2, 4 … minutes, at most every 30 minutes), and once when the peer answers again, with
 * how long it was gone. A poller that fails every few seconds for hours thus writes a handful of
 * lines, not thousands. Thread-safe.
 */
public final class OutageReport {

    static final long FIRST_REPEAT_MILLIS = 30_000;
    static final long LONGEST_REPEAT_MILLIS = 30 * 60_000;

    private final Logger log;
    private final String peer;
    private final LongSupplier clock;
    private long since = -1;
    private long nextReport;
    private long repeat;
    private long failures;

    /** Reports outages of {@code peer} (as named in the lines, e.g. "ESGM corbaloc::…") to {@code log}. */
    public OutageReport(Logger log, String peer) {
        this(log, peer, System::currentTimeMillis);
    }

    /** As above, with a clock of milliseconds (for tests). */
    public OutageReport(Logger log, String peer, LongSupplier clock) {
        this.log = Objects.requireNonNull(log, "log");
        this.peer = Objects.requireNonNull(peer, "peer");
        this.clock = Objects.requireNonNull(clock, "clock");
    }

    /**
     * Records a failed attempt to reach the peer; logs a warning with {@code problem} where the
     * outage begins or a repeat is due.
     *
     * @return whether a line was logged
     */
    public synchronized boolean failed(String problem) {
        long now = clock.getAsLong();
        failures++;
        if (since < 0) {
            since = now;
            repeat = FIRST_REPEAT_MILLIS;
            nextReport = now + repeat;
            log.warn("{} cannot be reached: {}; retrying, and saying so again in {}", peer, problem, human(repeat));
            return true;
        }
        if (now >= nextReport) {
            repeat = Math.min(repeat * 2, LONGEST_REPEAT_MILLIS);
            nextReport = now + repeat;
            log.warn("{} still cannot be reached after {} ({} attempts): {}; next report in {}", peer,
                    human(now - since), failures, problem, human(repeat));
            return true;
        }
        return false;
    }

    /**
     * Records that the peer answered; logs that it is back where an outage was reported.
     *
     * @return whether a line was logged
     */
    public synchronized boolean recovered() {
        if (since < 0) {
            return false;
        }
        long gone = clock.getAsLong() - since;
        log.info("{} answers again after {} ({} failed attempts)", peer, human(gone), failures);
        since = -1;
        failures = 0;
        return true;
    }

    /** Returns whether an outage is under way. */
    public synchronized boolean isOut() {
        return since >= 0;
    }

    static String human(long millis) {
        Duration d = Duration.ofMillis(Math.max(0, millis));
        if (d.toMinutes() >= 60) {
            return d.toHours() + " h " + d.toMinutesPart() + " min";
        }
        if (d.getSeconds() >= 60) {
            return d.toMinutes() + " min " + d.toSecondsPart() + " s";
        }
        return d.getSeconds() + " s";
    }
}
