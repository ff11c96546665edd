package macs.ofai.learning.comparison;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;

import org.junit.jupiter.api.Test;

import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.TrajectoryDataException;
import macs.ofai.learning.data.types.Action;
import macs.ofai.learning.data.types.ColorBlob;
import macs.ofai.learning.data.types.Index;
import macs.ofai.learning.data.types.Point2dFeature;

/** Each comparator on hand-computed cases (DESIGN 4). */
class ComparatorsTest {
    static final double EPS = 1e-12;

    static GenericTrajectory<Double> d(long[] t, double... v) {
        return GenericTrajectory.ofDoubles("x", t, v);
    }

    static GenericTrajectory<Double> d(double... v) {
        long[] t = new long[v.length];
        for (int i = 0; i < v.length; i++) {
            t[i] = 10L * i;
        }
        return d(t, v);
    }

    static GenericTrajectory<Index> ix(int... v) {
        GenericTrajectory<Index> t = new GenericTrajectory<>("i", Index.class);
        for (int i = 0; i < v.length; i++) {
            t.add(i, new Index(v[i]));
        }
        return t;
    }

    final ComparatorDoubleArea area = new ComparatorDoubleArea();
    final ComparatorDoubleCorrelation corr = new ComparatorDoubleCorrelation();

    @Test
    void areaOfHandComputedPairs() {
        // |1-2|+|2-2|+|3-1| = 3 over max 2+2+3 = 7
        assertEquals(3.0 / 7.0, area.compare(d(1, 2, 3), d(2, 2, 1)), EPS);
        assertEquals(0.0, area.compare(d(1, 2, 3), d(1, 2, 3)), EPS);
        // scale matters: 2s vs s = 1/2
        assertEquals(0.5, area.compare(d(2, 4, 6), d(1, 2, 3)), EPS);
        // both all zero: 0; zero vs something: 1
        assertEquals(0.0, area.compare(d(0, 0, 0), d(0, 0, 0)), EPS);
        assertEquals(1.0, area.compare(d(0, 0, 0), d(1, 1, 1)), EPS);
        // opposite signs are capped at 1
        assertEquals(1.0, area.compare(d(1, 1), d(-1, -1)), EPS);
    }

    @Test
    void areaOnUnequalLengthsAndStamps() {
        // (0,0),(20,2) against (0,0),(10,1),(20,2): on 3 points the first is 0,1,2 -> equal
        assertEquals(0.0, area.compare(d(new long[] {0, 20}, 0, 2), d(new long[] {0, 10, 20}, 0, 1, 2)), EPS);
        // stamps shifted and stretched: relative time makes them the same
        assertEquals(0.0, area.compare(d(new long[] {100, 200, 300}, 1, 5, 9), d(new long[] {0, 1000, 2000}, 1, 5, 9)), EPS);
        // irregular stamps: (0,0),(30,3),(40,4) at 3 points: 0, 2 (interpolated at 20), 4
        GenericTrajectory<Double> irregular = d(new long[] {0, 30, 40}, 0, 3, 4);
        assertArrayEquals(new double[] {0, 2, 4}, TimeAxis.resample(irregular, 3), EPS);
        // against 0,2,5: |0|+|0|+|1| over 0+2+5
        assertEquals(1.0 / 7.0, area.compare(irregular, d(0, 2, 5)), EPS);
    }

    @Test
    void emptyAndSingleSample() {
        GenericTrajectory<Double> empty = d();
        assertEquals(0.0, area.compare(empty, d()), EPS);
        assertEquals(1.0, area.compare(empty, d(1, 2)), EPS);
        assertEquals(0.0, corr.compare(empty, d()), EPS);
        assertEquals(1.0, corr.compare(d(1, 2), empty), EPS);
        // a single sample is a constant on the axis
        assertEquals(0.0, area.compare(d(2), d(2, 2, 2)), EPS);
        assertEquals(1.0 / 3.0, area.compare(d(3), d(2, 2, 2)), EPS);
        assertEquals(0.0, corr.compare(d(5), d(1, 1)), EPS);
        assertEquals(1.0, corr.compare(d(5), d(1, 2, 3)), EPS);
    }

    @Test
    void correlationIgnoresScaleAndOffsetButNotShape() {
        GenericTrajectory<Double> s = d(0, 1, 4, 9, 16, 9, 4, 1, 0, 0);
        GenericTrajectory<Double> scaled = d(10, 13, 22, 37, 58, 37, 22, 13, 10, 10);
        assertEquals(0.0, corr.compare(s, scaled), 1e-12);
        GenericTrajectory<Double> inverted = d(0, -1, -4, -9, -16, -9, -4, -1, 0, 0);
        assertEquals(1.0, corr.compare(s, inverted), 1e-12);
        // constants: 1 with constants, 0 with anything else
        assertEquals(0.0, corr.compare(d(3, 3, 3), d(7, 7, 7)), EPS);
        assertEquals(1.0, corr.compare(d(3, 3, 3), d(1, 2, 3)), EPS);
    }

    @Test
    void correlationFindsTheBestSmallLag() {
        // 20 points, lags up to 2: b is a shifted by one sample
        double[] a = new double[20];
        double[] b = new double[20];
        for (int i = 0; i < 20; i++) {
            a[i] = Math.sin(i * 0.7) + 0.1 * i;
            b[i] = Math.sin((i - 1) * 0.7) + 0.1 * (i - 1);
        }
        assertEquals(0.0, corr.compare(d(a), d(b)), 1e-12);
        // hand-computed lag 0 Pearson of (1,2,3,4) and (1,3,2,4) = 0.8; lags allowed: floor(0.4) = 0
        assertEquals(0.2, corr.compare(d(1, 2, 3, 4), d(1, 3, 2, 4)), 1e-12);
    }

    @Test
    void indexAndActionCountDifferingPositions() {
        ComparatorIndex c = new ComparatorIndex();
        assertEquals(0.25, c.compare(ix(1, 2, 3, 4), ix(1, 2, 3, 5)), EPS);
        assertEquals(0.0, c.compare(ix(7), ix(7, 7, 7)), EPS);
        // unequal lengths: (1,2) on 4 points by nearest sample = 1,1,2,2 against 1,1,2,3
        assertEquals(0.25, c.compare(ix(1, 2), ix(1, 1, 2, 3)), EPS);
        assertEquals(1.0, c.compare(ix(), ix(1)), EPS);
        assertEquals(0.0, c.compare(ix(), ix()), EPS);
        // the coded batch gives the same distances to the bit, and within() agrees
        List<GenericTrajectory<Index>> some = List.of(ix(1, 2, 3, 4), ix(1, 2, 3, 5), ix(7), ix(7, 7, 7), ix(1, 2),
                ix(1, 1, 2, 3), ix());
        DistanceBatch b = c.prepare(some);
        for (int i = 0; i < some.size(); i++) {
            for (int j = 0; j < some.size(); j++) {
                double expected = c.compare(some.get(i), some.get(j));
                assertEquals(expected, b.distance(i, j), 0.0);
                for (double th : new double[] {0.0, 0.25, 0.5}) {
                    assertEquals(expected <= th, b.within(i, j, th));
                }
            }
        }
        ComparatorAction a = new ComparatorAction();
        GenericTrajectory<Action> x = new GenericTrajectory<>("a", Action.class);
        GenericTrajectory<Action> y = new GenericTrajectory<>("a", Action.class);
        String[] xs = {"idle", "lift", "lift", "idle"};
        String[] ys = {"idle", "lift", "idle", "idle"};
        for (int i = 0; i < 4; i++) {
            x.add(i, new Action(xs[i]));
            y.add(i, new Action(ys[i]));
        }
        assertEquals(0.25, a.compare(x, y), EPS);
    }

    @Test
    void colorBlobAndPoint2dFeature() {
        ComparatorColorBlob c = new ComparatorColorBlob();
        GenericTrajectory<ColorBlob> a = new GenericTrajectory<>("b", ColorBlob.class);
        GenericTrajectory<ColorBlob> b = new GenericTrajectory<>("b", ColorBlob.class);
        a.add(0, new ColorBlob(0, 0, 100, 255, 0, 0));
        b.add(0, new ColorBlob(30, 40, 50, 255, 0, 0));
        // position 50/(50+50) = 1/2, size 50/100 = 1/2, colour 0: mean 1/3
        assertEquals(1.0 / 3.0, c.compare(a, b), EPS);
        assertEquals(0.0, c.compare(a, a), EPS);
        ComparatorPoint2dFeature p = new ComparatorPoint2dFeature();
        GenericTrajectory<Point2dFeature> x = new GenericTrajectory<>("p", Point2dFeature.class);
        GenericTrajectory<Point2dFeature> y = new GenericTrajectory<>("p", Point2dFeature.class);
        x.add(0, new Point2dFeature(0, 0, 2, 0));
        y.add(0, new Point2dFeature(0, 20, 2, Math.PI / 2));
        // position 20/(20+20) = 1/2, scale 0, orientation (π/2)/π = 1/2: mean 1/3
        assertEquals(1.0 / 3.0, p.compare(x, y), EPS);
    }

    @Test
    void nanIsRefusedBeforeAnyComparison() {
        assertThrows(TrajectoryDataException.class, () -> d(1, Double.NaN));
    }

    @Test
    void batchesEqualPairwiseExactlyAndWithinAgreesWithDistance() {
        Random r = new Random(42);
        for (Comparator<Double> c : List.of(area, corr)) {
            List<GenericTrajectory<Double>> ts = new ArrayList<>();
            for (int i = 0; i < 40; i++) {
                int n = i % 3 == 0 ? 30 : 30 + r.nextInt(5); // mixed lengths
                long[] t = new long[n];
                double[] v = new double[n];
                long time = r.nextInt(100);
                double scale = 1 + r.nextInt(3);
                for (int k = 0; k < n; k++) {
                    time += 1 + r.nextInt(20);
                    t[k] = time;
                    v[k] = scale * Math.sin(k * 0.3) + 0.3 * r.nextGaussian() + (r.nextInt(5) == 0 ? -2 : 0);
                }
                ts.add(d(t, v));
            }
            ts.add(d());
            DistanceBatch b = c.prepare(ts);
            for (int i = 0; i < ts.size(); i++) {
                for (int j = 0; j < ts.size(); j++) {
                    double expected = c.compare(ts.get(i), ts.get(j));
                    assertEquals(expected, b.distance(i, j), 0.0, c.getName() + " " + i + "," + j);
                    assertTrue(expected >= 0 && expected <= 1);
                    for (double th : new double[] {0.0, 0.05, 0.2, 0.5, 0.9}) {
                        assertEquals(expected <= th, b.within(i, j, th), c.getName() + " within " + th);
                    }
                }
            }
        }
        // and with one common length: the matrix path
        List<GenericTrajectory<Double>> same = new ArrayList<>();
        for (int i = 0; i < 30; i++) {
            double[] v = new double[64];
            for (int k = 0; k < 64; k++) {
                v[k] = (1 + i % 4) * Math.cos(k * 0.2) + 0.05 * r.nextGaussian();
            }
            same.add(d(v));
        }
        for (Comparator<Double> c : List.of(area, corr)) {
            DistanceBatch b = c.prepare(same);
            for (int i = 0; i < same.size(); i++) {
                for (int j = 0; j < same.size(); j++) {
                    double expected = c.compare(same.get(i), same.get(j));
                    assertEquals(expected, b.distance(i, j), 0.0);
                    for (double th : new double[] {0.01, 0.1, 0.3}) {
                        assertEquals(expected <= th, b.within(i, j, th));
                    }
                }
            }
        }
    }

    @Test
    void factoryFindsEveryBuiltInByTypeAndName() {
        ComparatorFactory f = ComparatorFactory.getDefault();
        assertEquals(List.of("java.lang.Double-Area", "java.lang.Double-Correlation"),
                f.getComparators(Double.class).stream().map(Comparator::getName).toList());
        assertEquals(1, f.getComparators(Index.class).size());
        assertEquals(1, f.getComparators(Action.class).size());
        assertEquals(1, f.getComparators(ColorBlob.class).size());
        assertEquals(1, f.getComparators(Point2dFeature.class).size());
        assertEquals(List.of(), f.getComparators(String.class));
        assertTrue(f.forName("macs.ofai.learning.data.types.Index").isPresent());
    }
}
