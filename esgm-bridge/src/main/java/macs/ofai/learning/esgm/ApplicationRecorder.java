package macs.ofai.learning.esgm;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Consumer;

import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.TrajectoryDataException;
import macs.ofai.learning.data.TrajectorySet;

/**
 * Cuts behaviour applications out of time-stamped channel data (spec 4.1: "storing the recorded
 * TrajectorySets with the appropriate length, including pre- and post-application phase").
 *
 * <p>The behaviour-state channel decides: an application of behaviour B begins at the stamp of the
 * first state showing B active and ends at the stamp of the last one before the state shows
 * something else. Its TrajectorySet holds, for every channel, the samples stamped from
 * {@code begin - preLength} to {@code end + postLength} (both included), with begin and end of
 * application set; it is complete once every channel has delivered a sample stamped after
 * {@code end + postLength}, or, for channels that lag or fell silent, once the behaviour-state
 * channel has and {@code graceMillis} of wall-clock time have passed (the lagging channels are then
 * named in a warning). Applications may overlap; each is cut independently. An application longer
 * than {@code maximumLength} is dropped with a warning (its end never came, or the state stream
 * is broken), so the buffers stay bounded.
 *
 * <p>The buffers keep only what a pending or future application can still need. Not thread-safe:
 * one thread feeds it.
 */
public final class ApplicationRecorder {

    /** A completed application: the behaviour (= ApplicationSpace ID) and its TrajectorySet. */
    public record Recorded(String behaviour, TrajectorySet set) {
    }

    /** One channel's samples in stamp order. */
    private static final class Channel {
        final String name;
        final Class<?> type;
        long[] times = new long[64];
        Object[] values = new Object[64];
        int from;
        int size;

        Channel(String name, Class<?> type) {
            this.name = name;
            this.type = type;
        }

        long latest() {
            return size > from ? times[size - 1] : Long.MIN_VALUE;
        }

        void add(long t, Object v) {
            if (size == times.length) {
                if (from > times.length / 2) {
                    compact();
                } else {
                    times = Arrays.copyOf(times, times.length * 2);
                    values = Arrays.copyOf(values, values.length * 2);
                }
            }
            times[size] = t;
            values[size] = v;
            size++;
        }

        void compact() {
            int n = size - from;
            System.arraycopy(times, from, times, 0, n);
            System.arraycopy(values, from, values, 0, n);
            Arrays.fill(values, n, size, null);
            from = 0;
            size = n;
        }

        /** Drops samples stamped before {@code t}. */
        void dropBefore(long t) {
            while (from < size && times[from] < t) {
                values[from] = null;
                from++;
            }
        }

        int lowerBound(long t) {
            int lo = from;
            int hi = size;
            while (lo < hi) {
                int mid = (lo + hi) >>> 1;
                if (times[mid] < t) {
                    lo = mid + 1;
                } else {
                    hi = mid;
                }
            }
            return lo;
        }
    }

    private static final class Application {
        final String behaviour;
        final long begin;
        long end;
        boolean ended;
        long stateReachedAt = -1;

        Application(String behaviour, long begin) {
            this.behaviour = behaviour;
            this.begin = begin;
            this.end = begin;
        }
    }

    private final String stateChannel;
    private final long preLength;
    private final long postLength;
    private final long maximumLength;
    private final long graceMillis;
    private final Consumer<String> warn;
    private final Map<String, Channel> channels = new LinkedHashMap<>();
    private final List<Application> ended = new ArrayList<>();
    private Application current;
    private boolean overlong;
    private long lastStateStamp = Long.MIN_VALUE;

    /**
     * @param stateChannel  the name of the behaviour-state channel (its values are {@link BehaviourState})
     * @param preLength     milliseconds recorded before the begin of an application
     * @param postLength    milliseconds recorded after its end
     * @param maximumLength the longest application kept (ms)
     * @param graceMillis   wall-clock wait for lagging channels
     * @param warn          where warnings go
     */
    public ApplicationRecorder(String stateChannel, long preLength, long postLength, long maximumLength,
            long graceMillis, Consumer<String> warn) {
        if (preLength < 0 || postLength < 0 || maximumLength <= 0 || graceMillis < 0) {
            throw new IllegalArgumentException("lengths must be >= 0 and the maximum length > 0");
        }
        this.stateChannel = stateChannel;
        this.preLength = preLength;
        this.postLength = postLength;
        this.maximumLength = maximumLength;
        this.graceMillis = graceMillis;
        this.warn = warn;
    }

    /** The latest stamp of a channel, or {@link Long#MIN_VALUE} where it has none held. */
    public long latest(String channel) {
        Channel c = channels.get(channel);
        return c == null ? Long.MIN_VALUE : c.latest();
    }

    /** The stored type of a channel, or null where it has had no sample yet. */
    public Class<?> typeOf(String channel) {
        Channel c = channels.get(channel);
        return c == null ? null : c.type;
    }

    /**
     * Adds a sample of the stored type of its channel (fixed by its first sample). The caller
     * has checked the order: stamps of a channel must increase strictly.
     *
     * @throws IllegalArgumentException if the stamp does not increase or the type differs
     */
    public void add(String channel, long stamp, Object storedValue) {
        Channel c = channels.computeIfAbsent(channel, n -> new Channel(n, storedValue.getClass()));
        if (c.type != storedValue.getClass()) {
            throw new IllegalArgumentException("channel '" + channel + "' holds " + c.type.getName() + ", not "
                    + storedValue.getClass().getName());
        }
        if (c.size > 0 && stamp <= c.times[c.size - 1]) {
            throw new IllegalArgumentException("channel '" + channel + "': stamp " + stamp
                    + " does not follow " + c.times[c.size - 1]);
        }
        c.add(stamp, storedValue);
    }

    /**
     * Adds a sample of the behaviour-state channel: stored as its {@link BehaviourState#toAction()}
     * and followed by the application detector.
     */
    public void addState(long stamp, BehaviourState state) {
        add(stateChannel, stamp, state.toAction());
        lastStateStamp = stamp;
        if (current != null && state.applies(current.behaviour)) {
            current.end = stamp;
            if (!overlong && stamp - current.begin > maximumLength) {
                warn.accept("behaviour '" + current.behaviour + "' has been active since " + current.begin
                        + " for more than the maximum application length " + maximumLength
                        + " ms: the application is dropped");
                overlong = true;
            }
            return;
        }
        if (current != null) {
            if (!overlong) {
                current.ended = true;
                ended.add(current);
            }
            current = null;
            overlong = false;
        }
        if (state.active()) {
            current = new Application(state.behaviour(), stamp);
        }
    }

    /** The applications begun or ended and not yet recorded, in words (for a warning at stop). */
    public List<String> describePending() {
        List<String> out = new ArrayList<>();
        for (Application a : ended) {
            out.add("'" + a.behaviour + "' " + a.begin + ".." + a.end + " (waiting for frames after "
                    + (a.end + postLength) + ")");
        }
        if (current != null && !overlong) {
            out.add("'" + current.behaviour + "' since " + current.begin + " (still active)");
        }
        return out;
    }

    /** Applications begun or ended and not yet recorded. */
    public int pending() {
        return ended.size() + (current != null && !overlong ? 1 : 0);
    }

    /**
     * The applications that are complete now, oldest first; the buffers are then trimmed.
     *
     * @param nowMillis the wall clock (for the grace of lagging channels)
     */
    public List<Recorded> poll(long nowMillis) {
        List<Recorded> out = new ArrayList<>();
        for (Iterator<Application> it = ended.iterator(); it.hasNext();) {
            Application a = it.next();
            long deadline = a.end + postLength;
            if (lastStateStamp <= deadline) {
                continue;
            }
            if (a.stateReachedAt < 0) {
                a.stateReachedAt = nowMillis;
            }
            List<String> lagging = new ArrayList<>();
            for (Channel c : channels.values()) {
                if (c.latest() <= deadline) {
                    lagging.add(c.name);
                }
            }
            if (!lagging.isEmpty() && nowMillis - a.stateReachedAt < graceMillis) {
                continue;
            }
            if (!lagging.isEmpty()) {
                warn.accept("application of '" + a.behaviour + "' at " + a.begin + ": channels " + lagging
                        + " delivered nothing after " + deadline + " within " + graceMillis
                        + " ms; recorded with what they had");
            }
            try {
                out.add(new Recorded(a.behaviour, cut(a)));
            } catch (TrajectoryDataException e) {
                // beyond a TrajectorySet's documented maximum (TrajectorySet.MAX_SAMPLES and the like)
                warn.accept("application of '" + a.behaviour + "' at " + a.begin + " is not stored: " + e.getMessage());
            }
            it.remove();
        }
        trim();
        return out;
    }

    /** Forgets every application in progress or pending (monitoring stopped): none is stored half. */
    public void reset() {
        current = null;
        overlong = false;
        ended.clear();
    }

    /** The ID of the TrajectorySet of the application beginning at {@code begin}: sorts by time. */
    public static String setID(long begin) {
        return String.format("ts%013d", begin);
    }

    @SuppressWarnings({"unchecked", "rawtypes"})
    private TrajectorySet cut(Application a) {
        TrajectorySet set = new TrajectorySet(setID(a.begin));
        long lo = a.begin - preLength;
        long hi = a.end + postLength;
        List<String> empty = new ArrayList<>();
        for (Channel c : channels.values()) {
            int from = c.lowerBound(lo);
            int to = c.lowerBound(hi + 1);
            if (to <= from) {
                empty.add(c.name);
                continue;
            }
            GenericTrajectory t = new GenericTrajectory(c.name, c.type, to - from);
            if (c.type == Double.class) {
                for (int i = from; i < to; i++) {
                    t.addDouble(c.times[i], (Double) c.values[i]);
                }
            } else {
                for (int i = from; i < to; i++) {
                    t.add(c.times[i], c.values[i]);
                }
            }
            set.add(t);
        }
        if (!empty.isEmpty()) {
            warn.accept("application of '" + a.behaviour + "' at " + a.begin + ": channels " + empty
                    + " have no sample in " + lo + ".." + hi + " and are left out of TrajectorySet " + set.getID());
        }
        set.setBeginOfApplication(a.begin);
        set.setEndOfApplication(a.end);
        return set;
    }

    private void trim() {
        long keep = lastStateStamp == Long.MIN_VALUE ? Long.MIN_VALUE : lastStateStamp;
        if (current != null && !overlong) {
            keep = Math.min(keep, current.begin);
        }
        for (Application a : ended) {
            keep = Math.min(keep, a.begin);
        }
        if (keep == Long.MIN_VALUE) {
            return;
        }
        long from = keep - preLength;
        for (Channel c : channels.values()) {
            c.dropBefore(from);
        }
    }
}
