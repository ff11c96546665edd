package macs.ofai.robot.esgm;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import macs.ofai.esgm.EntityFrame;
import macs.ofai.esgm.EntityStructureGenerationModulePOA;
import macs.ofai.esgm.PullResult;
import macs.ofai.esgm.StampedFrame;
import macs.ofai.esgm.StreamInfo;
import macs.ofai.esgm.UnknownStream;
import macs.ofai.learning.esgm.DataStructureConverter;
import macs.ofai.robot.kurt2.Kurt2;
import macs.ofai.robot.kurt2.behaviour.BehaviourRunner;

/**
 * The robot's ESGM (the project's {@code idl/esgm.idl}): the servant that turns samples of the
 * Kurt2 driver and the behaviour runner into the streams of {@link RobotStreams}, one frame per
 * stream per {@link #sample(long)}, and serves them to pulls. Each stream holds its last
 * {@code history} frames (a ring, as a real ESGM's); a pull from an older position starts at the
 * oldest frame held, and {@code first_held} says so.
 *
 * <p>It also keeps how far its readers have pulled the behaviour-state stream ({@link #backlog()}),
 * so that a simulated robot that runs faster than real time can wait for them instead of
 * outrunning its own history. Thread-safe: one thread samples, the ORB's threads pull.
 */
public final class RobotEsgm extends EntityStructureGenerationModulePOA {
    /** The most frames one pull returns when the client asks for no limit. */
    public static final int MAX_FRAMES_PER_PULL = 10_000;

    private static final class Ring {
        final String entity;
        final StampedFrame[] frames;
        long next;
        long pulledTo;

        Ring(String entity, int capacity) {
            this.entity = entity;
            this.frames = new StampedFrame[capacity];
        }

        long firstHeld() {
            return Math.max(0, next - frames.length);
        }

        void add(long stamp, EntityFrame f) {
            frames[(int) (next % frames.length)] = new StampedFrame(next, stamp, f);
            next++;
        }
    }

    private final Kurt2 base;
    private final BehaviourRunner runner;
    private final java.util.function.Supplier<macs.ofai.learning.data.types.ColorBlob> camera;
    private final DataStructureConverter converter = new DataStructureConverter();
    private final Map<String, Ring> streams = new LinkedHashMap<>();
    private final Ring stateStream;
    private final long[] lastTicks = new long[2];
    private final String[] lastBehaviour = {RobotStreams.NO_BEHAVIOUR};
    private long lastStamp = Long.MIN_VALUE;
    private long lastPullNanos;

    /**
     * An ESGM over {@code base} and {@code runner} holding the last {@code history} frames of each
     * stream.
     *
     * @throws IllegalArgumentException for a history below 1
     */
    public RobotEsgm(Kurt2 base, BehaviourRunner runner, int history) {
        this(base, runner, history, null);
    }

    /**
     * An ESGM over {@code base}, {@code runner} and the blob detection {@code camera} (null: the
     * robot has no camera, and the ESGM no camera stream) holding the last {@code history} frames of
     * each stream.
     *
     * @throws IllegalArgumentException for a history below 1
     */
    public RobotEsgm(Kurt2 base, BehaviourRunner runner, int history,
            java.util.function.Supplier<macs.ofai.learning.data.types.ColorBlob> camera) {
        if (history < 1) {
            throw new IllegalArgumentException("an ESGM history of " + history + " frames holds nothing");
        }
        this.base = base;
        this.runner = runner;
        this.camera = camera;
        for (RobotStreams.Stream s : RobotStreams.all(camera != null)) {
            streams.put(s.name(), new Ring(s.entity(), history));
        }
        this.stateStream = streams.get(RobotStreams.BEHAVIOUR_STATE);
        long[] t = base.encoderTicks();
        lastTicks[0] = t[0];
        lastTicks[1] = t[1];
    }

    /**
     * Samples the robot and appends a frame stamped {@code stampMillis} to every stream.
     *
     * @throws IllegalArgumentException if the stamp does not follow the last one
     */
    public void sample(long stampMillis) {
        Object[] values = RobotStreams.sample(base, runner, lastTicks, lastBehaviour, camera);
        List<RobotStreams.Stream> all = RobotStreams.all(camera != null);
        EntityFrame[] frames = new EntityFrame[values.length];
        for (int i = 0; i < values.length; i++) {
            frames[i] = converter.toFrame(values[i]);
        }
        synchronized (this) {
            if (stampMillis <= lastStamp) {
                throw new IllegalArgumentException("ESGM sample stamped " + stampMillis + " does not follow " + lastStamp);
            }
            lastStamp = stampMillis;
            for (int i = 0; i < frames.length; i++) {
                streams.get(all.get(i).name()).add(stampMillis, frames[i]);
            }
        }
    }

    /**
     * Frames of the behaviour-state stream not yet pulled by any reader, or 0 when no reader has
     * pulled for {@code quietMillis} (then nobody waits for the robot).
     */
    public synchronized long backlog(long quietMillis) {
        if (lastPullNanos == 0 || System.nanoTime() - lastPullNanos > quietMillis * 1_000_000L) {
            return 0;
        }
        return stateStream.next - stateStream.pulledTo;
    }

    /** Frames of the behaviour-state stream not yet pulled (whether or not a reader is there). */
    public synchronized long backlog() {
        return stateStream.next - stateStream.pulledTo;
    }

    /** Frames each stream has had so far. */
    public synchronized long frames() {
        return stateStream.next;
    }

    @Override
    public synchronized StreamInfo[] list_streams() {
        StreamInfo[] out = new StreamInfo[streams.size()];
        int i = 0;
        for (Map.Entry<String, Ring> e : streams.entrySet()) {
            out[i++] = new StreamInfo(e.getKey(), e.getValue().entity, e.getValue().next);
        }
        return out;
    }

    @Override
    public synchronized PullResult pull(String stream, long from, int maxFrames) throws UnknownStream {
        Ring r = streams.get(stream);
        if (r == null) {
            throw new UnknownStream("no stream '" + stream + "' (offered: " + String.join(", ", streams.keySet()) + ")",
                    stream);
        }
        lastPullNanos = System.nanoTime();
        long firstHeld = r.firstHeld();
        int limit = maxFrames <= 0 ? MAX_FRAMES_PER_PULL : Math.min(maxFrames, MAX_FRAMES_PER_PULL);
        // "from" is unsigned on the wire; a client's negative value means "very far ahead".
        long begin = from < 0 ? r.next : Math.max(from, firstHeld);
        if (begin >= r.next) {
            r.pulledTo = Math.max(r.pulledTo, r.next);
            return new PullResult(firstHeld, Math.max(from < 0 ? r.next : from, r.next), new StampedFrame[0]);
        }
        long end = Math.min(r.next, begin + limit);
        StampedFrame[] out = new StampedFrame[(int) (end - begin)];
        for (long p = begin; p < end; p++) {
            out[(int) (p - begin)] = r.frames[(int) (p % r.frames.length)];
        }
        r.pulledTo = Math.max(r.pulledTo, end);
        return new PullResult(firstHeld, end, out);
    }

    @Override
    public synchronized long current_time() {
        return lastStamp == Long.MIN_VALUE ? base.clock().millis() : lastStamp;
    }
}
