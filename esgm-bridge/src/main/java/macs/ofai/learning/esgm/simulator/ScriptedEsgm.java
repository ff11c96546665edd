package macs.ofai.learning.esgm.simulator;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.LongSupplier;

import macs.ofai.esgm.EntityStructureGenerationModulePOA;
import macs.ofai.esgm.PullResult;
import macs.ofai.esgm.StampedFrame;
import macs.ofai.esgm.StreamInfo;
import macs.ofai.esgm.UnknownStream;

/**
 * The servant of the ESGM interface that plays a {@link SimulationScript}: a frame becomes
 * available once the script clock has reached its stamp (a frame with a falling stamp becomes
 * available with its predecessor). Frames stay available for ever unless a history is set, in
 * which case only the last {@code history} available frames of each stream are held, as a real
 * ESGM's ring buffer would.
 */
public final class ScriptedEsgm extends EntityStructureGenerationModulePOA {

    /** The most frames one pull returns when the client asks for no limit. */
    public static final int MAX_FRAMES_PER_PULL = 10_000;

    private record Served(String name, String entity, StampedFrame[] frames, long[] availableFrom) {
    }

    private final Map<String, Served> streams = new LinkedHashMap<>();
    private final LongSupplier clock;
    private final int history;

    /**
     * @param script  what to serve
     * @param clock   the script clock (ms, on the script's time axis): frames stamped up to it are
     *                available; {@code () -> Long.MAX_VALUE} serves everything at once
     * @param history frames held per stream (0 = all)
     */
    public ScriptedEsgm(SimulationScript script, LongSupplier clock, int history) {
        this.clock = clock;
        this.history = history;
        for (SimulationScript.Stream s : script.streams()) {
            List<SimulationScript.Frame> f = s.frames();
            StampedFrame[] frames = new StampedFrame[f.size()];
            long[] from = new long[f.size()];
            long max = Long.MIN_VALUE;
            for (int i = 0; i < frames.length; i++) {
                frames[i] = new StampedFrame(i, f.get(i).stamp(), f.get(i).frame());
                // Available in order: a falling stamp does not make a frame available early.
                max = Math.max(max, f.get(i).stamp());
                from[i] = max;
            }
            streams.put(s.name(), new Served(s.name(), s.entity(), frames, from));
        }
    }

    /** How many frames of the stream are available at the script time {@code now}. */
    private static int available(Served s, long now) {
        long[] from = s.availableFrom();
        int lo = 0;
        int hi = from.length;
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (from[mid] <= now) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        return lo;
    }

    @Override
    public StreamInfo[] list_streams() {
        long now = clock.getAsLong();
        StreamInfo[] out = new StreamInfo[streams.size()];
        int i = 0;
        for (Served s : streams.values()) {
            out[i++] = new StreamInfo(s.name(), s.entity(), available(s, now));
        }
        return out;
    }

    @Override
    public PullResult pull(String stream, long from, int maxFrames) throws UnknownStream {
        Served s = streams.get(stream);
        if (s == null) {
            throw new UnknownStream("no stream '" + stream + "' (offered: " + String.join(", ", streams.keySet()) + ")",
                    stream);
        }
        int n = available(s, clock.getAsLong());
        long firstHeld = history > 0 ? Math.max(0, n - history) : 0;
        int limit = maxFrames <= 0 ? MAX_FRAMES_PER_PULL : Math.min(maxFrames, MAX_FRAMES_PER_PULL);
        // "from" is unsigned on the wire; a client's negative value means "very far ahead".
        long begin = from < 0 ? n : Math.max(from, firstHeld);
        if (begin >= n) {
            return new PullResult(firstHeld, Math.max(from < 0 ? n : from, n), new StampedFrame[0]);
        }
        int b = (int) begin;
        int e = (int) Math.min(n, begin + limit);
        StampedFrame[] out = new StampedFrame[e - b];
        System.arraycopy(s.frames(), b, out, 0, out.length);
        return new PullResult(firstHeld, e, out);
    }

    @Override
    public long current_time() {
        return clock.getAsLong();
    }
}
