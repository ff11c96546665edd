package macs.ofai.learning.clustering;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;

import org.junit.jupiter.api.Test;

import macs.ofai.learning.comparison.Comparator;
import macs.ofai.learning.comparison.ComparatorDoubleArea;
import macs.ofai.learning.comparison.ComparatorDoubleCorrelation;
import macs.ofai.learning.comparison.ComparatorFactory;
import macs.ofai.learning.comparison.ComparatorIndex;
import macs.ofai.learning.comparison.DistanceBatch;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.data.types.Index;
import macs.ofai.learning.demo.SyntheticSpaces;

/** Clustering on several threads gives the labels and numbering of one thread. */
class ParallelClusteringTest {

    /** Groups of noisy shapes plus pure noise: many singletons, so the tests are split. */
    static List<GenericTrajectory<Double>> doubles(Random r, int count, int n, double noiseShare) {
        List<GenericTrajectory<Double>> ts = new ArrayList<>();
        long[] t = new long[n];
        for (int k = 0; k < n; k++) {
            t[k] = 10L * k;
        }
        for (int i = 0; i < count; i++) {
            double[] v = new double[n];
            boolean noise = r.nextDouble() < noiseShare;
            int kind = r.nextInt(6);
            for (int k = 0; k < n; k++) {
                v[k] = noise ? r.nextGaussian() + (r.nextBoolean() ? 0 : 3)
                        : (1 + 0.2 * kind) * (2 + Math.sin(k * 0.1 * (1 + kind % 3))) + 0.05 * r.nextGaussian();
            }
            ts.add(GenericTrajectory.ofDoubles("x", t, v));
        }
        return ts;
    }

    @Test
    void parallelSingleLinkageEqualsSequentialOnRandomBatches() {
        Random r = new Random(21);
        for (int trial = 0; trial < 4; trial++) {
            int count = 400 + r.nextInt(500);
            int n = 16 + r.nextInt(48);
            List<GenericTrajectory<Double>> ts = doubles(r, count, n, 0.3 + 0.6 * r.nextDouble());
            for (Comparator<Double> c : List.of(new ComparatorDoubleArea(), new ComparatorDoubleCorrelation())) {
                DistanceBatch batch = c.prepare(ts);
                for (double th : new double[] {0.05, 0.2}) {
                    int[] one = ThresholdClusterer.singleLinkage(batch, th);
                    for (int threads : new int[] {2, 5}) {
                        assertArrayEquals(one, ThresholdClusterer.singleLinkage(batch, th, threads),
                                c.getName() + " trial " + trial + " threshold " + th + " threads " + threads);
                    }
                    // without group bounds, every test is a pair test: the same again
                    assertArrayEquals(one, ThresholdClusterer.singleLinkage(ThresholdClustererTest.withoutBounds(batch), th, 2));
                }
            }
        }
    }

    @Test
    void manyClustersAreActuallyTestedInParallel() {
        // 2,000 noise series far apart: about 2,000 live clusters at the end, above the split size (512)
        Random r = new Random(22);
        List<GenericTrajectory<Double>> ts = doubles(r, 2000, 32, 1.0);
        DistanceBatch batch = new ComparatorDoubleArea().prepare(ts);
        int[] one = ThresholdClusterer.singleLinkage(batch, 0.1);
        int clusters = java.util.Arrays.stream(one).max().orElse(-1) + 1;
        assertTrue(clusters > 1000, clusters + " clusters");
        java.util.Set<String> threads = java.util.concurrent.ConcurrentHashMap.newKeySet();
        DistanceBatch spying = new DistanceBatch() {
            @Override
            public int size() {
                return batch.size();
            }

            @Override
            public double distance(int i, int j) {
                return batch.distance(i, j);
            }

            @Override
            public boolean within(int i, int j, double threshold) {
                threads.add(Thread.currentThread().getName());
                return batch.within(i, j, threshold);
            }
        };
        assertArrayEquals(one, ThresholdClusterer.singleLinkage(spying, 0.1, 2));
        assertTrue(threads.size() >= 2, "tests ran on " + threads);
    }

    @Test
    void categoricalParallelEqualsSequential() {
        Random r = new Random(23);
        List<GenericTrajectory<Index>> ts = new ArrayList<>();
        for (int i = 0; i < 1200; i++) {
            var t = new GenericTrajectory<>("i", Index.class);
            int kind = r.nextInt(3);
            for (int k = 0; k < 24; k++) {
                t.add(10L * k, new Index(r.nextInt(3) == 0 ? r.nextInt(12) : kind + (k > 12 ? 3 : 0)));
            }
            ts.add(t);
        }
        DistanceBatch batch = new ComparatorIndex().prepare(ts);
        for (double th : new double[] {0.0, 0.1, 0.3}) {
            assertArrayEquals(ThresholdClusterer.singleLinkage(batch, th), ThresholdClusterer.singleLinkage(batch, th, 2));
        }
    }

    @Test
    void trajectoryClustererGivesTheSameClusterersOnAnyNumberOfThreads() {
        for (long seed = 1; seed <= 2; seed++) {
            ApplicationSpace space = SyntheticSpaces.lift(150, 5, 48, 0.05 * seed, seed);
            // and noise sets, so that some clusterings have hundreds of clusters
            Random r = new Random(seed);
            for (int i = 0; i < 560; i++) {
                TrajectorySet s = new TrajectorySet(String.format("zz%04d", i));
                for (String id : space.getTrajectorySets().iterator().next().getTrajectoryIDs()) {
                    var model = space.getTrajectorySets().iterator().next().trajectory(id);
                    if (model.getType() == Double.class) {
                        double[] v = new double[48];
                        long[] t = new long[48];
                        for (int k = 0; k < 48; k++) {
                            v[k] = r.nextGaussian();
                            t[k] = 10L * k;
                        }
                        s.add(GenericTrajectory.ofDoubles(id, t, v));
                    }
                }
                space.addTrajectorySet(s);
            }
            List<ThresholdClusterer> one = new TrajectoryClusterer(ComparatorFactory.getDefault(), Part.COMPLETE,
                    ClusteringThresholds.defaults()).threads(1).cluster(space);
            for (int threads : new int[] {2, 5}) {
                List<ThresholdClusterer> many = new TrajectoryClusterer(ComparatorFactory.getDefault(), Part.COMPLETE,
                        ClusteringThresholds.defaults()).threads(threads).cluster(space);
                assertEquals(one.size(), many.size());
                for (int k = 0; k < one.size(); k++) {
                    assertEquals(one.get(k), many.get(k), "seed " + seed + ", " + one.get(k) + ", threads " + threads);
                    assertArrayEquals(one.get(k).getLabels(), many.get(k).getLabels());
                }
            }
            assertTrue(one.stream().anyMatch(c -> c.getNumberOfClusters() > 512),
                    "some clustering is large enough to be split: " + one);
        }
    }

    @Test
    void threadsBelowOneAreRefusedNamingTheParameter() {
        var c = new TrajectoryClusterer(ComparatorFactory.getDefault(), Part.COMPLETE, ClusteringThresholds.defaults());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> c.threads(0));
        assertTrue(e.getMessage().contains("Threads"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> ThresholdClusterer.singleLinkage(
                new ComparatorDoubleArea().prepare(List.of()), 0.1, 0));
        assertEquals(Runtime.getRuntime().availableProcessors(), TrajectoryClusterer.defaultThreads());
    }
}
