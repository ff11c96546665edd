package macs.ofai.learning.channelExtraction;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Set;
import java.util.SortedSet;
import java.util.TreeMap;
import java.util.TreeSet;

import macs.ofai.learning.characterisation.CueSpace;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.partitioning.Partitioner;

/**
 * The cue channels of each partition by what tells its TrajectorySets from the others before the
 * behaviour is applied ({@link GraphChannelExtractor.CueMethod#DISCRIMINATIVE}, DESIGN 13).
 *
 * <p>The sets' pre-application views are placed in a {@link CueSpace} over every candidate
 * channel (a channel every set holds with a pre-application sample, not named as ignored). For a
 * partition p, a set of channels S is scored by how well a set's nearest other set on S (leave one
 * out, 1-nearest-neighbour) tells whether it is in p: the balanced accuracy, the mean of the share
 * of p's members found in p and of the others found outside it (0.5 is chance, 1 perfect; the
 * share of the rare side counts as much as that of the common one). Channels are added greedily,
 * each time the one that raises the score most (the first in ID order on a tie), while the score
 * rises by at least {@value #MINIMUM_GAIN} and S has fewer than {@value #MAXIMUM_CHANNELS}
 * channels. S is p's cue channels if its score is at least {@value #MINIMUM_SEPARATION};
 * otherwise p has no cue channel (its pre-application view is not distinguishable), and so has a
 * partition of fewer than {@code minimumSupport} sets.
 *
 * <p>Above {@value #MAXIMUM_SAMPLE} sets, the scores are computed on a deterministic sample of
 * that many: every partition's sets (by {@link Partitioner#partitionOf}) in ID order, each taken
 * with the same stride. Cost: O(n² · channels) memory and O(n² · channels² · partitions) time for
 * n ≤ {@value #MAXIMUM_SAMPLE} sets.
 */
final class DiscriminativeCueSelection {
    /** The least rise of the score for a channel to be added. */
    static final double MINIMUM_GAIN = 0.01;
    /** The least score of a partition's cue channels. */
    static final double MINIMUM_SEPARATION = 0.75;
    /** The most cue channels of one partition. */
    static final int MAXIMUM_CHANNELS = 4;
    /** The most sets the scores are computed on. */
    static final int MAXIMUM_SAMPLE = 600;

    /** The cue channels of each partition, and the score each reached (NaN where none was tried). */
    record Result(List<SortedSet<String>> channels, double[] separation) {
    }

    private DiscriminativeCueSelection() {
    }

    static Result select(ApplicationSpace space, Partitioner partitioner, Set<String> ignored, int minimumSupport) {
        int partitions = partitioner.getNumberOfPartitions();
        List<SortedSet<String>> out = new ArrayList<>();
        double[] separation = new double[partitions];
        java.util.Arrays.fill(separation, Double.NaN);
        List<TrajectorySet> sample = sample(space, partitioner);
        SortedSet<String> candidates = candidates(sample, ignored);
        if (sample.size() < 2 || candidates.isEmpty()) {
            for (int p = 0; p < partitions; p++) {
                out.add(Collections.emptySortedSet());
            }
            return new Result(out, separation);
        }
        CueSpace cueSpace = CueSpace.fit(sample, candidates, CueSpace.DEFAULT_POINTS);
        int n = sample.size();
        List<CueSpace.View> views = new ArrayList<>(n);
        for (TrajectorySet s : sample) {
            views.add(cueSpace.view(s));
        }
        List<CueSpace.Channel> channels = cueSpace.channels();
        float[][] d = new float[channels.size()][];
        for (int c = 0; c < channels.size(); c++) {
            float[] m = new float[n * n];
            for (int i = 0; i < n; i++) {
                for (int j = i + 1; j < n; j++) {
                    float v = (float) cueSpace.channelDistance2(c, views.get(i), views.get(j));
                    m[i * n + j] = v;
                    m[j * n + i] = v;
                }
            }
            d[c] = m;
        }
        for (int p = 0; p < partitions; p++) {
            Set<String> members = partitioner.getMembers(p);
            boolean[] in = new boolean[n];
            int inside = 0;
            for (int i = 0; i < n; i++) {
                in[i] = members.contains(sample.get(i).getID());
                inside += in[i] ? 1 : 0;
            }
            if (members.size() < minimumSupport || inside == 0 || inside == n) {
                out.add(Collections.emptySortedSet());
                continue;
            }
            float[] sum = new float[n * n];
            List<Integer> chosen = new ArrayList<>();
            double best = 0.5;
            while (chosen.size() < MAXIMUM_CHANNELS) {
                int bestChannel = -1;
                double bestScore = -1;
                for (int c = 0; c < channels.size(); c++) {
                    if (chosen.contains(c)) {
                        continue;
                    }
                    double score = balancedAccuracy(sum, d[c], in, n);
                    if (score > bestScore) {
                        bestScore = score;
                        bestChannel = c;
                    }
                }
                if (bestChannel < 0 || bestScore < best + MINIMUM_GAIN) {
                    break;
                }
                chosen.add(bestChannel);
                best = bestScore;
                float[] add = d[bestChannel];
                for (int k = 0; k < sum.length; k++) {
                    sum[k] += add[k];
                }
                if (best >= 1.0) {
                    break;
                }
            }
            separation[p] = best;
            TreeSet<String> ids = new TreeSet<>();
            if (best >= MINIMUM_SEPARATION) {
                chosen.forEach(c -> ids.add(channels.get(c).id()));
            }
            out.add(Collections.unmodifiableSortedSet(ids));
        }
        return new Result(out, separation);
    }

    /** Leave-one-out 1-NN balanced accuracy of membership on the distances {@code sum + extra} (squared). */
    private static double balancedAccuracy(float[] sum, float[] extra, boolean[] in, int n) {
        int insideRight = 0;
        int inside = 0;
        int outsideRight = 0;
        for (int i = 0; i < n; i++) {
            int nearest = -1;
            float least = Float.POSITIVE_INFINITY;
            int row = i * n;
            for (int j = 0; j < n; j++) {
                if (j == i) {
                    continue;
                }
                float v = sum[row + j] + extra[row + j];
                if (v < least) {
                    least = v;
                    nearest = j;
                }
            }
            boolean right = in[nearest] == in[i];
            if (in[i]) {
                inside++;
                insideRight += right ? 1 : 0;
            } else {
                outsideRight += right ? 1 : 0;
            }
        }
        return 0.5 * ((double) insideRight / inside + (double) outsideRight / (n - inside));
    }

    /** The channels every sampled set holds with a pre-application sample, of one data type, minus the ignored. */
    private static SortedSet<String> candidates(List<TrajectorySet> sets, Set<String> ignored) {
        TreeMap<String, String> types = new TreeMap<>();
        TreeSet<String> out = null;
        for (TrajectorySet s : sets) {
            TreeSet<String> here = new TreeSet<>();
            for (String id : s.getTrajectoryIDs()) {
                var t = s.getTrajectory(id);
                if (ignored.contains(id) || Part.PRE.select(t).isEmpty()) {
                    continue;
                }
                String type = t.getType().getCanonicalName();
                if (types.computeIfAbsent(id, k -> type).equals(type)) {
                    here.add(id);
                }
            }
            if (out == null) {
                out = here;
            } else {
                out.retainAll(here);
            }
        }
        if (out == null) {
            return new TreeSet<>();
        }
        // a channel whose type changed between sets was left out where it did; leave it out everywhere
        for (TrajectorySet s : sets) {
            out.removeIf(id -> !s.getTrajectory(id).getType().getCanonicalName().equals(types.get(id)));
        }
        return out;
    }

    /** The sets in ID order, or above {@value #MAXIMUM_SAMPLE} an even share of each partition's. */
    private static List<TrajectorySet> sample(ApplicationSpace space, Partitioner partitioner) {
        List<TrajectorySet> all = new ArrayList<>(space.getTrajectorySets());
        all.sort(java.util.Comparator.comparing(TrajectorySet::getID));
        if (all.size() <= MAXIMUM_SAMPLE) {
            return all;
        }
        TreeMap<Integer, List<TrajectorySet>> byPartition = new TreeMap<>();
        for (TrajectorySet s : all) {
            byPartition.computeIfAbsent(partitioner.partitionOf(s), k -> new ArrayList<>()).add(s);
        }
        double stride = (double) all.size() / MAXIMUM_SAMPLE;
        List<TrajectorySet> out = new ArrayList<>();
        for (List<TrajectorySet> group : byPartition.values()) {
            int take = Math.max(1, (int) Math.round(group.size() / stride));
            for (int k = 0; k < take; k++) {
                out.add(group.get((int) ((long) k * group.size() / take)));
            }
        }
        out.sort(java.util.Comparator.comparing(TrajectorySet::getID));
        return out;
    }
}
