package macs.ofai.learning.clustering;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Collections;
import java.util.HashMap;
import java.util.HashSet;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.Set;

import org.junit.jupiter.api.Test;

import macs.ofai.learning.comparison.ComparatorDoubleArea;
import macs.ofai.learning.comparison.ComparatorDoubleCorrelation;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;

/** Single linkage: chains, numbering by first member, order independence, new trajectories. */
class ThresholdClustererTest {

    static GenericTrajectory<Double> constant(double v) {
        return GenericTrajectory.ofDoubles("c", new long[] {0, 10, 20}, new double[] {v, v, v});
    }

    @Test
    void chainsLinkAndNumberingFollowsFirstMember() {
        // area distance of constants a, b: |a-b|/max(a,b). 1.0–1.1–1.21 chain at 0.095 < t=0.1;
        // 1.0 vs 1.21 is 0.17 > t, linked only through 1.1. 5 is alone.
        List<GenericTrajectory<Double>> ts = List.of(constant(5), constant(1.0), constant(1.21), constant(1.1));
        ThresholdClusterer c = ThresholdClusterer.cluster("c", new ComparatorDoubleArea(), Part.COMPLETE, 0.1,
                List.of("a", "b", "c", "d"), ts);
        assertArrayEquals(new int[] {0, 1, 1, 1}, c.getLabels());
        assertEquals(2, c.getNumberOfClusters());
        assertEquals(1, c.cluster(constant(1.15)));
        assertEquals(0, c.cluster(constant(5.2)));
        assertEquals(Clusterer.UNKNOWN, c.cluster(constant(3)));
        assertEquals(Clusterer.UNKNOWN, c.clusterOf("zz"));
    }

    /** The partition as sets of trajectory identities, whatever the numbering. */
    static Set<Set<Object>> partition(List<GenericTrajectory<Double>> ts, int[] labels) {
        Map<Integer, Set<Object>> m = new HashMap<>();
        for (int i = 0; i < ts.size(); i++) {
            m.computeIfAbsent(labels[i], k -> Collections.newSetFromMap(new IdentityHashMap<>())).add(ts.get(i));
        }
        return new HashSet<>(m.values());
    }

    @Test
    void oneClusterIsSaidInTheSingular() {
        ThresholdClusterer one = ThresholdClusterer.cluster("c", new ComparatorDoubleArea(), Part.COMPLETE, 0.1,
                List.of("a", "b"), List.of(constant(1.0), constant(1.05)));
        assertEquals(1, one.getNumberOfClusters());
        assertEquals("Clusterer[c (java.lang.Double-Area), 1 cluster]", one.toString());
        ThresholdClusterer two = ThresholdClusterer.cluster("c", new ComparatorDoubleArea(), Part.COMPLETE, 0.1,
                List.of("a", "b"), List.of(constant(1.0), constant(5)));
        assertTrue(two.toString().endsWith(", 2 clusters]"), two.toString());
    }

    @Test
    void clusteringDoesNotDependOnInputOrder() {
        Random r = new Random(7);
        for (int trial = 0; trial < 40; trial++) {
            List<GenericTrajectory<Double>> ts = new ArrayList<>();
            for (int i = 0; i < 25; i++) {
                double[] v = new double[32];
                int kind = r.nextInt(4);
                for (int k = 0; k < 32; k++) {
                    v[k] = (1 + kind) * Math.sin(k * (0.2 + 0.05 * kind)) + 2 + 0.1 * r.nextGaussian();
                }
                long[] t = new long[32];
                for (int k = 0; k < 32; k++) {
                    t[k] = 5L * k;
                }
                ts.add(GenericTrajectory.ofDoubles("x", t, v));
            }
            for (var cmp : List.of(new ComparatorDoubleArea(), new ComparatorDoubleCorrelation())) {
                int[] labels = ThresholdClusterer.singleLinkage(cmp.prepare(ts), 0.15);
                Set<Set<Object>> expected = partition(ts, labels);
                List<GenericTrajectory<Double>> shuffled = new ArrayList<>(ts);
                Collections.shuffle(shuffled, r);
                int[] again = ThresholdClusterer.singleLinkage(cmp.prepare(shuffled), 0.15);
                assertEquals(expected, partition(shuffled, again), cmp.getName() + " trial " + trial);
                // numbering by first member
                int next = 0;
                for (int l : again) {
                    if (l == next) {
                        next++;
                    }
                    org.junit.jupiter.api.Assertions.assertTrue(l < next);
                }
            }
        }
    }

    @Test
    void areaClusterBoundsGiveTheSameClustersAsAllPairs() {
        Random r = new Random(11);
        for (int trial = 0; trial < 6; trial++) {
            List<GenericTrajectory<Double>> ts = new ArrayList<>();
            for (int i = 0; i < 300; i++) {
                double[] v = new double[48];
                int kind = r.nextInt(5);
                double noise = trial % 2 == 0 ? 0.02 : 0.3;
                for (int k = 0; k < 48; k++) {
                    v[k] = (1 + kind * 0.15) * (2 + Math.sin(k * 0.1 * (1 + kind % 2))) * (1 + noise * r.nextGaussian());
                }
                long[] t = new long[48];
                for (int k = 0; k < 48; k++) {
                    t[k] = 10L * k;
                }
                ts.add(GenericTrajectory.ofDoubles("x", t, v));
            }
            var batch = new ComparatorDoubleArea().prepare(ts);
            org.junit.jupiter.api.Assertions.assertNotNull(batch.groupBounds());
            macs.ofai.learning.comparison.DistanceBatch allPairs = withoutBounds(batch);
            for (double th : new double[] {0.05, 0.1, 0.15, 0.3}) {
                assertArrayEquals(ThresholdClusterer.singleLinkage(allPairs, th), ThresholdClusterer.singleLinkage(batch, th),
                        "trial " + trial + " threshold " + th);
            }
        }
    }

    @Test
    void clusterBoundsGiveTheSameClustersAsAllPairs() {
        Random r = new Random(12);
        for (int trial = 0; trial < 6; trial++) {
            List<GenericTrajectory<Double>> ts = new ArrayList<>();
            for (int i = 0; i < 250; i++) {
                double[] v = new double[60];
                int kind = r.nextInt(4);
                double noise = trial % 3 == 0 ? 0.05 : (trial % 3 == 1 ? 0.4 : 1.5);
                int shift = r.nextInt(5);
                for (int k = 0; k < 60; k++) {
                    double x = (k + shift) / 60.0;
                    double shape = switch (kind) {
                        case 0 -> Math.sin(2 * Math.PI * x);
                        case 1 -> x * x;
                        case 2 -> Math.cos(6 * x);
                        default -> -x;
                    };
                    v[k] = 3 + shape + noise * 0.3 * r.nextGaussian();
                }
                long[] t = new long[60];
                for (int k = 0; k < 60; k++) {
                    t[k] = 10L * k;
                }
                ts.add(GenericTrajectory.ofDoubles("x", t, v));
            }
            var batch = new ComparatorDoubleCorrelation().prepare(ts);
            org.junit.jupiter.api.Assertions.assertNotNull(batch.groupBounds());
            macs.ofai.learning.comparison.DistanceBatch allPairs = withoutBounds(batch);
            for (double th : new double[] {0.02, 0.1, 0.2, 0.4}) {
                assertArrayEquals(ThresholdClusterer.singleLinkage(allPairs, th), ThresholdClusterer.singleLinkage(batch, th),
                        "trial " + trial + " threshold " + th);
            }
        }
    }

    @Test
    void aCorrelationGroupOfOneBoundsAsItsOwnBox() {
        Random r = new Random(14);
        List<GenericTrajectory<Double>> ts = new ArrayList<>();
        long[] t = new long[60];
        for (int k = 0; k < 60; k++) {
            t[k] = 10L * k;
        }
        for (int i = 0; i < 120; i++) {
            double[] v = new double[60];
            int kind = r.nextInt(3);
            for (int k = 0; k < 60; k++) {
                double x = k / 60.0;
                v[k] = (kind == 0 ? Math.sin(2 * Math.PI * x) : kind == 1 ? x * x : -x) + 0.3 * r.nextGaussian();
            }
            ts.add(GenericTrajectory.ofDoubles("x", t, v));
        }
        var g = new ComparatorDoubleCorrelation().prepare(ts).groupBounds();
        org.junit.jupiter.api.Assertions.assertNotNull(g);
        int ruledOut = 0;
        for (int i = 0; i < ts.size(); i++) {
            for (int j = 0; j < ts.size(); j += 7) {
                for (double th : new double[] {0.05, 0.2}) {
                    boolean one = g.mayBeWithin(i, g.summary(j), th);
                    // a box made of the same point twice: what a group of one stood for before
                    boolean box = g.mayBeWithin(i, g.merge(g.merge(g.summary(j), g.summary(j)), g.summary(j)), th);
                    assertEquals(box, one, i + " " + j + " " + th);
                    ruledOut += one ? 0 : 1;
                }
            }
        }
        org.junit.jupiter.api.Assertions.assertTrue(ruledOut > 0, "the bounds rule some groups out");
        // merging into a box leaves the members' own block sums as they were
        Object a = g.merge(g.summary(0), g.summary(1));
        Object b = g.merge(g.summary(2), g.summary(3));
        g.merge(a, b);
        for (int i = 0; i < ts.size(); i++) {
            assertEquals(g.mayBeWithin(i, g.merge(g.summary(0), g.summary(0)), 0.2), g.mayBeWithin(i, g.summary(0), 0.2));
        }
    }

    @Test
    void categoricalClusterBoundsGiveTheSameClustersAsAllPairs() {
        Random r = new Random(13);
        for (int trial = 0; trial < 4; trial++) {
            List<GenericTrajectory<macs.ofai.learning.data.types.Index>> ts = new ArrayList<>();
            for (int i = 0; i < 200; i++) {
                var t = new GenericTrajectory<>("i", macs.ofai.learning.data.types.Index.class);
                int kind = r.nextInt(3);
                for (int k = 0; k < 30; k++) {
                    int v = r.nextInt(10) < trial ? r.nextInt(6) : kind + (k > 15 ? 3 : 0);
                    t.add(10L * k, new macs.ofai.learning.data.types.Index(v));
                }
                ts.add(t);
            }
            var batch = new macs.ofai.learning.comparison.ComparatorIndex().prepare(ts);
            org.junit.jupiter.api.Assertions.assertNotNull(batch.groupBounds());
            macs.ofai.learning.comparison.DistanceBatch allPairs = withoutBounds(batch);
            for (double th : new double[] {0.0, 0.1, 0.2, 0.5}) {
                assertArrayEquals(ThresholdClusterer.singleLinkage(allPairs, th), ThresholdClusterer.singleLinkage(batch, th),
                        "trial " + trial + " threshold " + th);
            }
        }
    }

    /** The same distances without group bounds: clustering then tries every pair. */
    static macs.ofai.learning.comparison.DistanceBatch withoutBounds(macs.ofai.learning.comparison.DistanceBatch batch) {
        return new macs.ofai.learning.comparison.DistanceBatch() {
            @Override
            public int size() {
                return batch.size();
            }

            @Override
            public double distance(int i, int j) {
                return batch.distance(i, j);
            }
        };
    }

    @Test
    void partSelectsThePhaseCompared() {
        // pre phases differ, post phases are equal
        GenericTrajectory<Double> a = GenericTrajectory.ofDoubles("x", new long[] {0, 10, 20, 30}, new double[] {9, 9, 1, 1});
        GenericTrajectory<Double> b = GenericTrajectory.ofDoubles("x", new long[] {0, 10, 20, 30}, new double[] {0, 0, 1, 1});
        a.setBeginOfApplication(20);
        b.setBeginOfApplication(20);
        var post = ThresholdClusterer.cluster("x", new ComparatorDoubleArea(), Part.POST, 0.1, List.of("a", "b"), List.of(a, b));
        var pre = ThresholdClusterer.cluster("x", new ComparatorDoubleArea(), Part.PRE, 0.1, List.of("a", "b"), List.of(a, b));
        assertEquals(1, post.getNumberOfClusters());
        assertEquals(2, pre.getNumberOfClusters());
    }
}
