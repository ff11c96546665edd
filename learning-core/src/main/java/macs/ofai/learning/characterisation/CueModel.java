package macs.ofai.learning.characterisation;

import java.io.Serial;
import java.io.Serializable;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.SortedMap;
import java.util.SortedSet;
import java.util.TreeMap;
import java.util.TreeSet;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.partitioning.Partitioner;

/**
 * The cue events of an ApplicationSpace and what each foretells (spec 4.2, 5.1.5; DESIGN 13): which
 * pre-application views go with which outcome, learned from the partitions and the CUE channels.
 *
 * <p><b>Outcomes.</b> Each TrajectorySet's outcome is its partition ({@link Partitioner#partitionOf}:
 * the smallest DSG it fulfils); sets in no partition take no part. The views are those of a
 * {@link CueSpace} over the union of every partition's CUE channels.
 *
 * <p><b>Cue events.</b> Outcomes whose views cannot be told apart share one cue event: starting
 * from one group per outcome, the two groups whose members' views tell them apart worst (the
 * balanced accuracy of leave-one-out 1-nearest-neighbour among the two groups' sets, the share of
 * each group's sets whose nearest other set is of their own group, averaged over the two groups;
 * on a tie the pair where more sets are nearest to the other group, then the lower numbers) are
 * merged while that accuracy is below {@value #MERGE_BELOW}. A cue event so knows its outcomes with
 * their frequencies, and is never labelled by its majority alone. It is numbered by its lowest
 * outcome.
 *
 * <p><b>Prototypes.</b> Each cue event's views are grouped into modes (single linkage: views
 * within the mode threshold τ of each other, chained, are one mode); a mode's prototype is the
 * mean of its views (for categorical channels, the most frequent value at each point) and its
 * radius the farthest view from it. τ is chosen from {@link #THRESHOLDS} by five-fold stratified
 * cross-validation on the sets (the largest τ of the best macro-F1 of the answer below); τ = 0
 * keeps every distinct view, which makes the answer that of 1-nearest-neighbour.
 *
 * <p><b>The answer</b> ({@link #answer}) for a new set x: d<sub>j</sub> the distance from x to cue
 * event j's nearest prototype; P(j | x) ∝ exp(−(d<sub>j</sub>² − d<sub>min</sub>²) / 2h²) with h
 * the bandwidth (the 90th percentile of the sets' distances to their nearest other set, at least
 * {@value #MINIMUM_BANDWIDTH}); P(outcome | x) = Σ<sub>j</sub> P(j | x) · frequency of the outcome
 * in j. The cue event is the nearest; the predicted outcome the most probable, its probability the
 * confidence. x is an <em>unknown situation</em> (spec 5.1.6's empty answer) when it lies further
 * than the unknown distance outside every prototype's radius (twice the 99th percentile of the sets'
 * distances to their nearest other set, at least {@value #MINIMUM_UNKNOWN}).
 *
 * <p>Above {@value #MAXIMUM_SETS} sets the model is learned on an even sample of each partition's
 * sets in ID order. Cost: O(n²) distances for n sets, O(n) per answer. Immutable, Serializable.
 */
public final class CueModel implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    /** Two groups of outcomes whose views are told apart worse than this share one cue event. */
    public static final double MERGE_BELOW = 0.65;
    /** The mode thresholds tried, in distance units of the cue space; infinity: one mode per event. */
    public static final List<Double> THRESHOLDS = List.of(0.0, 0.25, 0.5, 1.0, 2.0, 4.0, Double.POSITIVE_INFINITY);
    /** The least bandwidth of the cue probabilities. */
    public static final double MINIMUM_BANDWIDTH = 0.25;
    /** The least unknown distance. */
    public static final double MINIMUM_UNKNOWN = 1.0;
    /** The most sets a model is learned on. */
    public static final int MAXIMUM_SETS = 1500;
    /** The folds of the cross-validation. */
    static final int FOLDS = 5;

    /** One mode of a cue event's views: its prototype (a view of the cue space), radius and number of views. */
    public record Mode(double[] centre, String[][] categories, double radius, int n) implements Serializable {
        @Serial
        private static final long serialVersionUID = 1L;

        public Mode {
            centre = centre.clone();
            categories = deepCopy(categories);
            if (n < 1 || !(radius >= 0)) {
                throw new IllegalArgumentException("a mode of " + n + " views, radius " + radius);
            }
        }

        CueSpace.View view() {
            return new CueSpace.View(centre, categories);
        }

        @Override
        public boolean equals(Object o) {
            return o instanceof Mode m && n == m.n && Double.compare(radius, m.radius) == 0
                    && Arrays.equals(centre, m.centre) && Arrays.deepEquals(categories, m.categories);
        }

        @Override
        public int hashCode() {
            return Arrays.hashCode(centre) * 31 + n;
        }
    }

    /**
     * What one channel showed over a cue event's sets: per numeric component the mean, standard
     * deviation, least and greatest value (over the sets and points, in the channel's unit); for a
     * categorical channel its most frequent value and that value's share.
     */
    public record ChannelSummary(String channel, List<String> components, double[] mean, double[] sd, double[] min,
            double[] max, String mode, double share) implements Serializable {
        @Serial
        private static final long serialVersionUID = 1L;

        public ChannelSummary {
            components = List.copyOf(components);
            mean = mean.clone();
            sd = sd.clone();
            min = min.clone();
            max = max.clone();
        }

        /** Whether the channel is numeric (its summary has components). */
        public boolean numeric() {
            return !components.isEmpty();
        }

        @Override
        public boolean equals(Object o) {
            return o instanceof ChannelSummary s && channel.equals(s.channel) && components.equals(s.components)
                    && Arrays.equals(mean, s.mean) && Arrays.equals(sd, s.sd) && Arrays.equals(min, s.min)
                    && Arrays.equals(max, s.max) && Objects.equals(mode, s.mode) && Double.compare(share, s.share) == 0;
        }

        @Override
        public int hashCode() {
            return channel.hashCode() * 31 + Arrays.hashCode(mean);
        }
    }

    /**
     * A cue event: the outcomes (partition → number of sets) it was followed by, its own cue channels
     * (those of its outcomes), its prototypes and what its channels showed.
     */
    public record CueEvent(int number, SortedSet<String> channels, SortedMap<Integer, Integer> outcomes, List<Mode> modes,
            List<ChannelSummary> summaries) implements Serializable {
        @Serial
        private static final long serialVersionUID = 1L;

        public CueEvent {
            channels = Collections.unmodifiableSortedSet(new TreeSet<>(channels));
            outcomes = Collections.unmodifiableSortedMap(new TreeMap<>(outcomes));
            modes = List.copyOf(modes);
            summaries = List.copyOf(summaries);
            if (outcomes.isEmpty() || modes.isEmpty()) {
                throw new IllegalArgumentException("cue event " + number + " without outcomes or prototypes");
            }
            if (number != outcomes.firstKey()) {
                throw new IllegalArgumentException("cue event " + number + " is numbered by its lowest outcome, "
                        + outcomes.firstKey());
            }
        }

        /** The number of sets the cue event was seen in. */
        public int support() {
            int n = 0;
            for (int c : outcomes.values()) {
                n += c;
            }
            return n;
        }

        /** The share of its sets that ended in {@code partition}. */
        public double frequency(int partition) {
            return outcomes.getOrDefault(partition, 0) / (double) support();
        }
    }

    /**
     * The answer for one set.
     *
     * @param event          the nearest cue event
     * @param distance       the distance to its nearest prototype
     * @param next           the second nearest cue event, or null where there is one only
     * @param nextDistance   its distance, or NaN
     * @param unknown        whether the set is an unknown situation (see the class comment)
     * @param cueProbability P(event | set)
     * @param outcomes       P(outcome | set) for every outcome of a positive probability, by partition
     * @param outcome        the most probable outcome (the lower partition on a tie)
     */
    public record Answer(CueEvent event, double distance, CueEvent next, double nextDistance, boolean unknown,
            double cueProbability, SortedMap<Integer, Double> outcomes, int outcome) implements Serializable {
        @Serial
        private static final long serialVersionUID = 1L;

        /** The probability of the predicted outcome. */
        public double confidence() {
            return outcomes.get(outcome);
        }
    }

    private final CueSpace space;
    private final List<CueEvent> events;
    private final double modeThreshold;
    private final double bandwidth;
    private final double unknownDistance;
    private final double validationAccuracy;
    private final double validationMacroF1;
    private final int sets;

    private CueModel(CueSpace space, List<CueEvent> events, double modeThreshold, double bandwidth, double unknownDistance,
            double validationAccuracy, double validationMacroF1, int sets) {
        this.space = space;
        this.events = List.copyOf(events);
        this.modeThreshold = modeThreshold;
        this.bandwidth = bandwidth;
        this.unknownDistance = unknownDistance;
        this.validationAccuracy = validationAccuracy;
        this.validationMacroF1 = validationMacroF1;
        this.sets = sets;
    }

    /**
     * A model made before (for readers).
     *
     * @throws IllegalArgumentException where the parts do not fit together
     */
    public static CueModel of(CueSpace space, List<CueEvent> events, double modeThreshold, double bandwidth,
            double unknownDistance, double validationAccuracy, double validationMacroF1, int sets) {
        Objects.requireNonNull(space, "space");
        if (events.isEmpty()) {
            throw new IllegalArgumentException("a cue model without cue events");
        }
        Set<Integer> seen = new TreeSet<>();
        int categorical = (int) space.channels().stream().filter(c -> !c.numeric()).count();
        for (CueEvent e : events) {
            for (int o : e.outcomes().keySet()) {
                if (!seen.add(o)) {
                    throw new IllegalArgumentException("outcome " + o + " in two cue events");
                }
            }
            for (Mode m : e.modes()) {
                if (m.centre().length != space.features() || m.categories().length != categorical) {
                    throw new IllegalArgumentException("cue event " + e.number() + ": a prototype of " + m.centre().length
                            + " features and " + m.categories().length + " categorical channels in a space of "
                            + space.features() + " and " + categorical);
                }
            }
        }
        if (!(modeThreshold >= 0) || !(bandwidth > 0) || !(unknownDistance > 0) || sets < 1) {
            throw new IllegalArgumentException("cue model: threshold " + modeThreshold + ", bandwidth " + bandwidth
                    + ", unknown distance " + unknownDistance + ", " + sets + " sets");
        }
        return new CueModel(space, events, modeThreshold, bandwidth, unknownDistance, validationAccuracy,
                validationMacroF1, sets);
    }

    /**
     * Learns the cue events of {@code space} from {@code partitioner}'s partitions and the CUE
     * channels {@code cues} found for them; null where no partition has a cue channel or fewer than
     * two outcomes have sets (said in {@code notes}).
     *
     * @throws EventCharacterisationException where a channel's type changes between sets or a value is not finite
     */
    public static CueModel learn(ApplicationSpace space, Partitioner partitioner, ChannelExtractor cues, List<String> notes) {
        TreeSet<String> union = new TreeSet<>();
        for (int p = 0; p < cues.getNumberOfPartitions(); p++) {
            union.addAll(cues.getRelevantChannels(p));
        }
        if (union.isEmpty()) {
            notes.add("no partition has a cue channel: no cue events");
            return null;
        }
        List<TrajectorySet> all = new ArrayList<>(space.getTrajectorySets());
        all.sort(Comparator.comparing(TrajectorySet::getID));
        List<TrajectorySet> sets = new ArrayList<>();
        List<Integer> labels = new ArrayList<>();
        int uncovered = 0;
        for (TrajectorySet s : all) {
            int p = partitioner.partitionOf(s);
            if (p < 0) {
                continue;
            }
            boolean covered = true;
            for (String c : union) {
                var t = s.getTrajectory(c);
                if (t == null || macs.ofai.learning.data.Part.PRE.select(t).isEmpty()) {
                    covered = false;
                    break;
                }
            }
            if (!covered) {
                uncovered++;
                continue;
            }
            sets.add(s);
            labels.add(p);
        }
        if (uncovered > 0) {
            notes.add(uncovered + " TrajectorySet(s) lack a cue channel or its pre-application part: not in the cue events");
        }
        if (sets.size() > MAXIMUM_SETS) {
            sample(sets, labels);
            notes.add("cue events learned on an even sample of " + sets.size() + " TrajectorySets");
        }
        if (labels.stream().distinct().count() < 2) {
            notes.add("the TrajectorySets with cue channels are of " + labels.stream().distinct().count()
                    + " outcome(s): no cue events");
            return null;
        }
        CueSpace cueSpace = CueSpace.fit(sets, union, CueSpace.DEFAULT_POINTS);
        // the views differ in type only if a channel changed type; CueSpace.view says which set
        List<CueSpace.View> views = new ArrayList<>();
        for (TrajectorySet s : sets) {
            views.add(cueSpace.view(s));
        }
        int n = sets.size();
        float[] d = new float[n * n];
        for (int i = 0; i < n; i++) {
            for (int j = i + 1; j < n; j++) {
                float v = (float) cueSpace.distance(views.get(i), views.get(j));
                d[i * n + j] = v;
                d[j * n + i] = v;
            }
        }
        int[] y = labels.stream().mapToInt(Integer::intValue).toArray();
        double[] nearest = nearestOther(d, n);
        double bandwidth = Math.max(MINIMUM_BANDWIDTH, percentile(nearest, 0.90));
        double unknown = Math.max(MINIMUM_UNKNOWN, 2 * percentile(nearest, 0.99));
        // cue event of each outcome
        Map<Integer, Integer> group = mergeOutcomes(d, n, y);
        int[] event = new int[n];
        for (int i = 0; i < n; i++) {
            event[i] = group.get(y[i]);
        }
        // the mode threshold by cross-validation
        int[] fold = folds(y);
        double bestThreshold = Double.POSITIVE_INFINITY;
        double[] best = {-1, -1};
        for (double tau : THRESHOLDS) {
            int[] predicted = new int[n];
            for (int f = 0; f < FOLDS; f++) {
                List<Integer> train = new ArrayList<>();
                List<Integer> test = new ArrayList<>();
                for (int i = 0; i < n; i++) {
                    (fold[i] == f ? test : train).add(i);
                }
                if (test.isEmpty()) {
                    continue;
                }
                List<CueEvent> evs = events(cueSpace, views, d, n, y, event, train, tau, List.of());
                CueModel m = new CueModel(cueSpace, evs, tau, bandwidth, unknown, 0, 0, train.size());
                for (int i : test) {
                    predicted[i] = m.answerView(views.get(i)).outcome();
                }
            }
            double[] score = scores(y, predicted);
            if (score[1] >= best[1]) { // ties to the larger threshold (THRESHOLDS rise)
                best = score;
                bestThreshold = tau;
            }
        }
        List<Integer> everyone = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            everyone.add(i);
        }
        List<CueEvent> evs = events(cueSpace, views, d, n, y, event, everyone, bestThreshold, sets);
        Map<Integer, SortedSet<String>> own = new TreeMap<>();
        for (CueEvent e : evs) {
            TreeSet<String> ch = new TreeSet<>();
            for (int o : e.outcomes().keySet()) {
                if (o < cues.getNumberOfPartitions()) {
                    ch.addAll(cues.getRelevantChannels(o));
                }
            }
            own.put(e.number(), ch.isEmpty() ? union : ch);
        }
        List<CueEvent> named = new ArrayList<>();
        for (CueEvent e : evs) {
            named.add(new CueEvent(e.number(), own.get(e.number()), e.outcomes(), e.modes(), e.summaries()));
        }
        return new CueModel(cueSpace, named, bestThreshold, bandwidth, unknown, best[0], best[1], n);
    }

    /** Keeps an even sample of each outcome's sets (in ID order), {@value #MAXIMUM_SETS} in all. */
    private static void sample(List<TrajectorySet> sets, List<Integer> labels) {
        TreeMap<Integer, List<Integer>> by = new TreeMap<>();
        for (int i = 0; i < sets.size(); i++) {
            by.computeIfAbsent(labels.get(i), k -> new ArrayList<>()).add(i);
        }
        double stride = (double) sets.size() / MAXIMUM_SETS;
        TreeSet<Integer> keep = new TreeSet<>();
        for (List<Integer> g : by.values()) {
            int take = Math.max(1, (int) Math.round(g.size() / stride));
            for (int k = 0; k < take; k++) {
                keep.add(g.get((int) ((long) k * g.size() / take)));
            }
        }
        List<TrajectorySet> s = new ArrayList<>();
        List<Integer> l = new ArrayList<>();
        for (int i : keep) {
            s.add(sets.get(i));
            l.add(labels.get(i));
        }
        sets.clear();
        sets.addAll(s);
        labels.clear();
        labels.addAll(l);
    }

    /** Each set's distance to its nearest other set. */
    private static double[] nearestOther(float[] d, int n) {
        double[] out = new double[n];
        for (int i = 0; i < n; i++) {
            float least = Float.POSITIVE_INFINITY;
            for (int j = 0; j < n; j++) {
                if (j != i && d[i * n + j] < least) {
                    least = d[i * n + j];
                }
            }
            out[i] = n > 1 ? least : 0;
        }
        return out;
    }

    /** The q-quantile (nearest rank) of {@code v}. */
    private static double percentile(double[] v, double q) {
        double[] s = v.clone();
        Arrays.sort(s);
        return s[Math.min(s.length - 1, (int) Math.ceil(q * s.length) - 1 < 0 ? 0 : (int) Math.ceil(q * s.length) - 1)];
    }

    /** Outcome → the lowest outcome of its group (see the class comment). */
    static Map<Integer, Integer> mergeOutcomes(float[] d, int n, int[] y) {
        TreeMap<Integer, TreeSet<Integer>> groups = new TreeMap<>();
        for (int v : y) {
            groups.computeIfAbsent(v, k -> new TreeSet<>()).add(v);
        }
        while (groups.size() > 1) {
            Integer[] keys = groups.keySet().toArray(Integer[]::new);
            double worst = Double.POSITIVE_INFINITY;
            int worstCrossed = -1;
            int a = -1;
            int b = -1;
            for (int i = 0; i < keys.length; i++) {
                for (int j = i + 1; j < keys.length; j++) {
                    double[] s = pairSeparation(d, n, y, groups.get(keys[i]), groups.get(keys[j]));
                    if (s[0] < worst || s[0] == worst && s[1] > worstCrossed) {
                        worst = s[0];
                        worstCrossed = (int) s[1];
                        a = keys[i];
                        b = keys[j];
                    }
                }
            }
            if (worst >= MERGE_BELOW) {
                break;
            }
            groups.get(a).addAll(groups.remove(b));
        }
        Map<Integer, Integer> out = new TreeMap<>();
        groups.forEach((k, g) -> g.forEach(o -> out.put(o, k)));
        return out;
    }

    /** {balanced accuracy, sets nearest to the other group} of telling groups A and B apart, leave one out. */
    private static double[] pairSeparation(float[] d, int n, int[] y, Set<Integer> a, Set<Integer> b) {
        int[] right = new int[2];
        int[] size = new int[2];
        int crossed = 0;
        for (int i = 0; i < n; i++) {
            int gi = a.contains(y[i]) ? 0 : b.contains(y[i]) ? 1 : -1;
            if (gi < 0) {
                continue;
            }
            float least = Float.POSITIVE_INFINITY;
            int gj = -1;
            for (int j = 0; j < n; j++) {
                if (j == i) {
                    continue;
                }
                int g = a.contains(y[j]) ? 0 : b.contains(y[j]) ? 1 : -1;
                if (g >= 0 && d[i * n + j] < least) {
                    least = d[i * n + j];
                    gj = g;
                }
            }
            size[gi]++;
            if (gj == gi) {
                right[gi]++;
            } else {
                crossed++;
            }
        }
        return new double[] {0.5 * ((double) right[0] / size[0] + (double) right[1] / size[1]), crossed};
    }

    /** Stratified folds: each outcome's sets, in order, dealt out to the folds in turn. */
    private static int[] folds(int[] y) {
        int[] fold = new int[y.length];
        Map<Integer, Integer> next = new TreeMap<>();
        for (int i = 0; i < y.length; i++) {
            int k = next.merge(y[i], 1, Integer::sum) - 1;
            fold[i] = k % FOLDS;
        }
        return fold;
    }

    /** {accuracy, macro-F1 over the outcomes that occur in {@code truth}}. */
    static double[] scores(int[] truth, int[] predicted) {
        TreeSet<Integer> classes = new TreeSet<>();
        for (int t : truth) {
            classes.add(t);
        }
        int right = 0;
        for (int i = 0; i < truth.length; i++) {
            right += truth[i] == predicted[i] ? 1 : 0;
        }
        double f1 = 0;
        for (int c : classes) {
            int tp = 0;
            int fp = 0;
            int fn = 0;
            for (int i = 0; i < truth.length; i++) {
                if (predicted[i] == c && truth[i] == c) {
                    tp++;
                } else if (predicted[i] == c) {
                    fp++;
                } else if (truth[i] == c) {
                    fn++;
                }
            }
            f1 += tp == 0 ? 0 : 2.0 * tp / (2.0 * tp + fp + fn);
        }
        return new double[] {(double) right / truth.length, f1 / classes.size()};
    }

    /** The cue events of the sets {@code members} (indices), their modes at threshold {@code tau}. */
    private static List<CueEvent> events(CueSpace cueSpace, List<CueSpace.View> views, float[] d, int n, int[] y,
            int[] event, List<Integer> members, double tau, List<TrajectorySet> sets) {
        TreeMap<Integer, List<Integer>> byEvent = new TreeMap<>();
        for (int i : members) {
            byEvent.computeIfAbsent(event[i], k -> new ArrayList<>()).add(i);
        }
        List<CueEvent> out = new ArrayList<>();
        for (List<Integer> m : byEvent.values()) {
            TreeMap<Integer, Integer> outcomes = new TreeMap<>();
            for (int i : m) {
                outcomes.merge(y[i], 1, Integer::sum);
            }
            List<Mode> modes = new ArrayList<>();
            for (List<Integer> component : components(d, n, m, tau)) {
                modes.add(mode(cueSpace, views, component));
            }
            List<ChannelSummary> summaries = sets.isEmpty() ? List.of() : summaries(cueSpace, m, sets);
            out.add(new CueEvent(outcomes.firstKey(), cueSpace.channelIDs(), outcomes, modes, summaries));
        }
        return out;
    }

    /** The single-linkage components of {@code members} at threshold {@code tau}, each in index order. */
    private static List<List<Integer>> components(float[] d, int n, List<Integer> members, double tau) {
        int k = members.size();
        int[] parent = new int[k];
        for (int i = 0; i < k; i++) {
            parent[i] = i;
        }
        for (int i = 0; i < k; i++) {
            for (int j = i + 1; j < k; j++) {
                if (d[members.get(i) * n + members.get(j)] <= tau) {
                    int ri = root(parent, i);
                    int rj = root(parent, j);
                    if (ri != rj) {
                        parent[Math.max(ri, rj)] = Math.min(ri, rj);
                    }
                }
            }
        }
        TreeMap<Integer, List<Integer>> by = new TreeMap<>();
        for (int i = 0; i < k; i++) {
            by.computeIfAbsent(root(parent, i), r -> new ArrayList<>()).add(members.get(i));
        }
        return new ArrayList<>(by.values());
    }

    private static int root(int[] parent, int i) {
        while (parent[i] != i) {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        return i;
    }

    /** The prototype of the views {@code component}: mean, per-point mode, radius. */
    private static Mode mode(CueSpace cueSpace, List<CueSpace.View> views, List<Integer> component) {
        int f = cueSpace.features();
        double[] centre = new double[f];
        for (int i : component) {
            double[] x = views.get(i).numeric();
            for (int k = 0; k < f; k++) {
                centre[k] += x[k];
            }
        }
        for (int k = 0; k < f; k++) {
            centre[k] /= component.size();
        }
        int categorical = views.get(component.get(0)).categorical().length;
        String[][] cats = new String[categorical][];
        for (int c = 0; c < categorical; c++) {
            String[] mode = new String[cueSpace.points()];
            for (int p = 0; p < cueSpace.points(); p++) {
                TreeMap<String, Integer> counts = new TreeMap<>();
                for (int i : component) {
                    counts.merge(views.get(i).categorical()[c][p], 1, Integer::sum);
                }
                int most = 0;
                for (Map.Entry<String, Integer> e : counts.entrySet()) {
                    if (e.getValue() > most) {
                        most = e.getValue();
                        mode[p] = e.getKey();
                    }
                }
            }
            cats[c] = mode;
        }
        CueSpace.View centreView = new CueSpace.View(centre, cats);
        double radius = 0;
        for (int i : component) {
            radius = Math.max(radius, cueSpace.distance(views.get(i), centreView));
        }
        return new Mode(centre, cats, radius, component.size());
    }

    /** What each channel of the cue space showed over the sets {@code members}, in the channels' units. */
    private static List<ChannelSummary> summaries(CueSpace cueSpace, List<Integer> members, List<TrajectorySet> sets) {
        List<ChannelSummary> out = new ArrayList<>();
        for (CueSpace.Channel c : cueSpace.channels()) {
            if (c.numeric()) {
                int k = c.components();
                List<String> comps = componentNames(c.dataType(), k);
                double[] mean = new double[k];
                double[] sd = new double[k];
                double[] min = new double[k];
                double[] max = new double[k];
                Arrays.fill(min, Double.POSITIVE_INFINITY);
                Arrays.fill(max, Double.NEGATIVE_INFINITY);
                int p = cueSpace.points();
                double[] sum = new double[k];
                double[] squares = new double[k];
                for (int i : members) {
                    double[][] r = RelativeTimeResampler.resampleNumeric(
                            macs.ofai.learning.data.Part.PRE.select(sets.get(i).getTrajectory(c.id())), p);
                    for (int j = 0; j < k; j++) {
                        for (int q = 0; q < p; q++) {
                            double v = r[j][q];
                            sum[j] += v;
                            squares[j] += v * v;
                            min[j] = Math.min(min[j], v);
                            max[j] = Math.max(max[j], v);
                        }
                    }
                }
                long count = (long) members.size() * p;
                for (int j = 0; j < k; j++) {
                    mean[j] = sum[j] / count;
                    sd[j] = Math.sqrt(Math.max(0, squares[j] / count - mean[j] * mean[j]));
                }
                out.add(new ChannelSummary(c.id(), comps, mean, sd, min, max, null, 0));
            } else {
                TreeMap<String, Integer> counts = new TreeMap<>();
                int total = 0;
                for (int i : members) {
                    for (String v : RelativeTimeResampler.resampleCategorical(
                            macs.ofai.learning.data.Part.PRE.select(sets.get(i).getTrajectory(c.id())), cueSpace.points())) {
                        counts.merge(v, 1, Integer::sum);
                        total++;
                    }
                }
                String mode = null;
                int most = 0;
                for (Map.Entry<String, Integer> e : counts.entrySet()) {
                    if (e.getValue() > most) {
                        most = e.getValue();
                        mode = e.getKey();
                    }
                }
                double[] none = new double[0];
                out.add(new ChannelSummary(c.id(), List.of(), none, none, none, none, mode, (double) most / total));
            }
        }
        return out;
    }

    /** The component names of a numeric type given by its canonical name (for summaries): "value" for a Number. */
    private static List<String> componentNames(String dataType, int k) {
        if (dataType.equals(macs.ofai.learning.data.types.ColorBlob.class.getCanonicalName())) {
            return RelativeTimeResampler.components(macs.ofai.learning.data.types.ColorBlob.class);
        }
        if (dataType.equals(macs.ofai.learning.data.types.Point2dFeature.class.getCanonicalName())) {
            return RelativeTimeResampler.components(macs.ofai.learning.data.types.Point2dFeature.class);
        }
        List<String> out = new ArrayList<>();
        for (int j = 0; j < k; j++) {
            out.add(k == 1 ? "value" : "component " + j);
        }
        return out;
    }

    /**
     * The answer for {@code set} (see the class comment).
     *
     * @throws EventCharacterisationException where the set lacks a cue channel or its pre-application
     *                                        part, or a value is not finite (the message names it)
     */
    public Answer answer(TrajectorySet set) {
        return answerView(space.view(set));
    }

    private Answer answerView(CueSpace.View x) {
        int k = events.size();
        double[] distance = new double[k];
        double outside = Double.POSITIVE_INFINITY;
        for (int j = 0; j < k; j++) {
            double least = Double.POSITIVE_INFINITY;
            for (Mode m : events.get(j).modes()) {
                double dist = space.distance(x, m.view());
                least = Math.min(least, dist);
                outside = Math.min(outside, dist - m.radius());
            }
            distance[j] = least;
        }
        Integer[] order = new Integer[k];
        for (int j = 0; j < k; j++) {
            order[j] = j;
        }
        Arrays.sort(order, Comparator.<Integer>comparingDouble(j -> distance[j]).thenComparingInt(j -> events.get(j).number()));
        double min = distance[order[0]];
        double[] weight = new double[k];
        double total = 0;
        for (int j = 0; j < k; j++) {
            weight[j] = Math.exp(-(distance[j] * distance[j] - min * min) / (2 * bandwidth * bandwidth));
            total += weight[j];
        }
        TreeMap<Integer, Double> outcomes = new TreeMap<>();
        for (int j = 0; j < k; j++) {
            double pj = weight[j] / total;
            CueEvent e = events.get(j);
            for (Map.Entry<Integer, Integer> o : e.outcomes().entrySet()) {
                double v = pj * o.getValue() / e.support();
                if (v > 0) {
                    outcomes.merge(o.getKey(), v, Double::sum);
                }
            }
        }
        int outcome = -1;
        double most = -1;
        for (Map.Entry<Integer, Double> o : outcomes.entrySet()) {
            if (o.getValue() > most) {
                most = o.getValue();
                outcome = o.getKey();
            }
        }
        CueEvent next = k > 1 ? events.get(order[1]) : null;
        return new Answer(events.get(order[0]), min, next, k > 1 ? distance[order[1]] : Double.NaN,
                outside > unknownDistance, weight[order[0]] / total, outcomes, outcome);
    }

    /** The cue space the views are compared in. */
    public CueSpace getSpace() {
        return space;
    }

    /** The cue events, by number. */
    public List<CueEvent> getEvents() {
        return events;
    }

    /** The cue event of that number, or null. */
    public CueEvent getEvent(int number) {
        for (CueEvent e : events) {
            if (e.number() == number) {
                return e;
            }
        }
        return null;
    }

    /** The cue event that outcome {@code partition} belongs to, or null where it has none. */
    public CueEvent eventOf(int partition) {
        for (CueEvent e : events) {
            if (e.outcomes().containsKey(partition)) {
                return e;
            }
        }
        return null;
    }

    /** The mode threshold τ chosen. */
    public double getModeThreshold() {
        return modeThreshold;
    }

    /** The bandwidth h of the cue probabilities. */
    public double getBandwidth() {
        return bandwidth;
    }

    /** The distance outside every prototype beyond which a set is an unknown situation. */
    public double getUnknownDistance() {
        return unknownDistance;
    }

    /** The share of the sets the cross-validation answered right (at the chosen threshold). */
    public double getValidationAccuracy() {
        return validationAccuracy;
    }

    /** The cross-validated macro-F1 over the outcomes (at the chosen threshold). */
    public double getValidationMacroF1() {
        return validationMacroF1;
    }

    /** The number of TrajectorySets the model was learned from. */
    public int getNumberOfSets() {
        return sets;
    }

    private static String[][] deepCopy(String[][] a) {
        String[][] out = new String[a.length][];
        for (int i = 0; i < a.length; i++) {
            out[i] = a[i].clone();
        }
        return out;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof CueModel m && space.equals(m.space) && events.equals(m.events)
                && Double.compare(modeThreshold, m.modeThreshold) == 0 && Double.compare(bandwidth, m.bandwidth) == 0
                && Double.compare(unknownDistance, m.unknownDistance) == 0
                && Double.compare(validationAccuracy, m.validationAccuracy) == 0
                && Double.compare(validationMacroF1, m.validationMacroF1) == 0 && sets == m.sets;
    }

    @Override
    public int hashCode() {
        return space.hashCode() * 31 + events.hashCode();
    }

    @Override
    public String toString() {
        return "CueModel[" + events.size() + " cue events on " + space.channelIDs() + ", τ " + modeThreshold
                + ", validated macro-F1 " + String.format(java.util.Locale.ROOT, "%.3f", validationMacroF1) + "]";
    }
}
