package macs.ofai.learning.characterisation;

import java.io.Serial;
import java.io.Serializable;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import java.util.Objects;
import java.util.SortedSet;
import java.util.TreeSet;

import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;

/**
 * The pre-application views of TrajectorySets as points of one space, so that cues can be
 * compared: the view of a set on channels C is, for each channel, its {@link Part#PRE} part put on
 * {@code points} relative times ({@link RelativeTimeResampler}); numeric components are
 * standardised by the mean and standard deviation over the sets the space was fitted on (a
 * constant feature is left unscaled), categorical channels (Index, Action, a behaviour state …)
 * keep their values.
 *
 * <p>The distance of two views is √(Σ<sub>c</sub> d<sub>c</sub>²) over the channels: for a numeric
 * channel d<sub>c</sub>² is the mean over its points and components of the squared difference of
 * the standardised values (so that every channel weighs alike, whatever its number of components),
 * for a categorical channel {@value #CATEGORICAL_WEIGHT} times the share of points whose values
 * differ (a wholly different channel counts as two standard deviations). Cost per distance: O(features).
 *
 * <p>Immutable and Serializable.
 */
public final class CueSpace implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    /** The points on the relative time axis of a view's channel, unless said otherwise. */
    public static final int DEFAULT_POINTS = 8;
    /** d² of a categorical channel whose every point differs. */
    public static final double CATEGORICAL_WEIGHT = 4.0;

    /** One channel of the space. */
    public record Channel(String id, String dataType, boolean numeric, int components, int offset) implements Serializable {
        @Serial
        private static final long serialVersionUID = 1L;
    }

    /** A set's view: the standardised numeric features and, per categorical channel, its values. */
    public record View(double[] numeric, String[][] categorical) {
    }

    private final List<Channel> channels;
    private final int points;
    private final double[] mean;
    private final double[] scale;

    private CueSpace(List<Channel> channels, int points, double[] mean, double[] scale) {
        this.channels = List.copyOf(channels);
        this.points = points;
        this.mean = mean;
        this.scale = scale;
    }

    /**
     * A space over {@code channelIDs} fitted on {@code sets}: the data type of each channel is the
     * first set's that holds it.
     *
     * @throws EventCharacterisationException where no set holds a channel, a channel's type changes
     *                                        between sets, or a value is not finite
     */
    public static CueSpace fit(List<TrajectorySet> sets, SortedSet<String> channelIDs, int points) {
        RelativeTimeResampler.checkPoints(points);
        List<Channel> out = new ArrayList<>();
        int offset = 0;
        for (String id : channelIDs) {
            Class<?> type = null;
            for (TrajectorySet s : sets) {
                GenericTrajectory<?> t = s.getTrajectory(id);
                if (t != null) {
                    type = t.getType();
                    break;
                }
            }
            if (type == null) {
                throw new EventCharacterisationException("cue channel '" + id + "' is in none of the "
                        + sets.size() + " TrajectorySets");
            }
            boolean numeric = RelativeTimeResampler.isNumeric(type);
            int components = numeric ? RelativeTimeResampler.components(type).size() : 1;
            out.add(new Channel(id, type.getCanonicalName(), numeric, components, offset));
            if (numeric) {
                offset += components * points;
            }
        }
        double[] mean = new double[offset];
        double[] scale = new double[offset];
        Arrays.fill(scale, 1.0);
        CueSpace raw = new CueSpace(out, points, new double[offset], scale.clone());
        List<double[]> rows = new ArrayList<>();
        for (TrajectorySet s : sets) {
            if (raw.covers(s)) {
                rows.add(raw.rawNumeric(s));
            }
        }
        for (int f = 0; f < offset; f++) {
            double sum = 0;
            for (double[] r : rows) {
                sum += r[f];
            }
            double m = rows.isEmpty() ? 0 : sum / rows.size();
            double squares = 0;
            for (double[] r : rows) {
                squares += (r[f] - m) * (r[f] - m);
            }
            double sd = rows.isEmpty() ? 0 : Math.sqrt(squares / rows.size());
            mean[f] = m;
            scale[f] = sd > 1e-12 * Math.max(1, Math.abs(m)) ? sd : 1.0;
        }
        return new CueSpace(out, points, mean, scale);
    }

    /** A space made before (for readers). */
    public static CueSpace of(List<Channel> channels, int points, double[] mean, double[] scale) {
        RelativeTimeResampler.checkPoints(points);
        int features = 0;
        for (Channel c : channels) {
            if (c.numeric()) {
                if (c.offset() != features) {
                    throw new IllegalArgumentException("cue channel '" + c.id() + "' at feature " + c.offset()
                            + ", expected " + features);
                }
                features += c.components() * points;
            }
        }
        if (mean.length != features || scale.length != features) {
            throw new IllegalArgumentException("cue space of " + features + " features, but " + mean.length + " means and "
                    + scale.length + " scales");
        }
        for (int f = 0; f < features; f++) {
            if (!Double.isFinite(mean[f]) || !(scale[f] > 0) || !Double.isFinite(scale[f])) {
                throw new IllegalArgumentException("cue space feature " + f + ": mean " + mean[f] + ", scale " + scale[f]);
            }
        }
        return new CueSpace(channels, points, mean.clone(), scale.clone());
    }

    /** The channels, in ID order. */
    public List<Channel> channels() {
        return channels;
    }

    /** The channel IDs, in order. */
    public SortedSet<String> channelIDs() {
        TreeSet<String> ids = new TreeSet<>();
        channels.forEach(c -> ids.add(c.id()));
        return Collections.unmodifiableSortedSet(ids);
    }

    public int points() {
        return points;
    }

    /** The number of numeric features. */
    public int features() {
        return mean.length;
    }

    /** The mean of numeric feature {@code f} over the sets fitted on, in the channel's unit. */
    public double mean(int f) {
        return mean[f];
    }

    /** The scale (standard deviation) of numeric feature {@code f}. */
    public double scale(int f) {
        return scale[f];
    }

    /** Whether {@code s} holds every channel, each with a pre-application sample of the channel's type. */
    public boolean covers(TrajectorySet s) {
        return missing(s) == null;
    }

    /** Why {@code s} cannot be placed in this space ("no trajectory 'x'", …), or null where it can. */
    public String missing(TrajectorySet s) {
        for (Channel c : channels) {
            GenericTrajectory<?> t = s.getTrajectory(c.id());
            if (t == null) {
                return "no trajectory '" + c.id() + "'";
            }
            if (!t.getType().getCanonicalName().equals(c.dataType())) {
                return "trajectory '" + c.id() + "' holds " + t.getType().getCanonicalName() + ", not " + c.dataType();
            }
            if (Part.PRE.select(t).isEmpty()) {
                return "trajectory '" + c.id() + "' has no sample before the begin of application";
            }
        }
        return null;
    }

    private double[] rawNumeric(TrajectorySet s) {
        double[] x = new double[mean.length];
        for (Channel c : channels) {
            if (!c.numeric()) {
                continue;
            }
            double[][] r = RelativeTimeResampler.resampleNumeric(Part.PRE.select(s.getTrajectory(c.id())), points);
            for (int j = 0; j < c.components(); j++) {
                for (int k = 0; k < points; k++) {
                    double v = r[j][k];
                    if (!Double.isFinite(v)) {
                        throw new EventCharacterisationException("TrajectorySet '" + s.getID() + "', trajectory '" + c.id()
                                + "': a value that is not finite");
                    }
                    x[c.offset() + j * points + k] = v;
                }
            }
        }
        return x;
    }

    /**
     * The view of {@code s}.
     *
     * @throws EventCharacterisationException where the set cannot be placed ({@link #missing}), or a
     *                                        value is not finite
     */
    public View view(TrajectorySet s) {
        String why = missing(s);
        if (why != null) {
            throw new EventCharacterisationException("TrajectorySet '" + s.getID() + "': " + why);
        }
        double[] x = rawNumeric(s);
        for (int f = 0; f < x.length; f++) {
            x[f] = (x[f] - mean[f]) / scale[f];
        }
        List<String[]> cat = new ArrayList<>();
        for (Channel c : channels) {
            if (!c.numeric()) {
                cat.add(RelativeTimeResampler.resampleCategorical(Part.PRE.select(s.getTrajectory(c.id())), points));
            }
        }
        return new View(x, cat.toArray(String[][]::new));
    }

    /** d_c² of channel {@code c} (an index into {@link #channels()}) between two views. */
    public double channelDistance2(int c, View a, View b) {
        Channel ch = channels.get(c);
        if (ch.numeric()) {
            int n = ch.components() * points;
            double sum = 0;
            for (int f = ch.offset(), end = ch.offset() + n; f < end; f++) {
                double d = a.numeric()[f] - b.numeric()[f];
                sum += d * d;
            }
            return sum / n;
        }
        int k = categoricalIndex(c);
        String[] x = a.categorical()[k];
        String[] y = b.categorical()[k];
        int differ = 0;
        for (int i = 0; i < points; i++) {
            if (!Objects.equals(x[i], y[i])) {
                differ++;
            }
        }
        return CATEGORICAL_WEIGHT * differ / points;
    }

    /** The position of categorical channel {@code c} among the categorical channels. */
    private int categoricalIndex(int c) {
        int k = 0;
        for (int i = 0; i < c; i++) {
            if (!channels.get(i).numeric()) {
                k++;
            }
        }
        return k;
    }

    /** The distance of two views (see the class comment). */
    public double distance(View a, View b) {
        double sum = 0;
        for (int c = 0; c < channels.size(); c++) {
            sum += channelDistance2(c, a, b);
        }
        return Math.sqrt(sum);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof CueSpace c && points == c.points && channels.equals(c.channels) && Arrays.equals(mean, c.mean)
                && Arrays.equals(scale, c.scale);
    }

    @Override
    public int hashCode() {
        return channels.hashCode() * 31 + Arrays.hashCode(mean);
    }

    @Override
    public String toString() {
        return "CueSpace" + channelIDs() + "[" + points + " points]";
    }
}
