package macs.ofai.learning.characterisation;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Test;

import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.TrajectoryDataException;
import macs.ofai.learning.data.types.Action;
import macs.ofai.learning.data.types.ColorBlob;
import macs.ofai.learning.data.types.Index;
import macs.ofai.learning.data.types.Point2dFeature;

class RelativeTimeResamplerTest {

    @Test
    void interpolatesLinearlyOnTheRelativeAxis() {
        // stamps 0, 10, 40: relative 0, 0.25, 1; points at 0, 0.25, 0.5, 0.75, 1 = times 0, 10, 20, 30, 40
        GenericTrajectory<Double> t = GenericTrajectory.ofDoubles("x", new long[] {0, 10, 40}, new double[] {0, 4, 10});
        double[][] r = RelativeTimeResampler.resampleNumeric(t, 5);
        // 20 lies 1/3 of the way from 10 (4) to 40 (10): 6; 30 two thirds: 8
        assertArrayEquals(new double[] {0, 4, 6, 8, 10}, r[0], 1e-12);
    }

    @Test
    void aSingleSampleIsAConstant() {
        GenericTrajectory<Double> t = GenericTrajectory.ofDoubles("x", new long[] {7}, new double[] {3.5});
        assertArrayEquals(new double[] {3.5, 3.5, 3.5}, RelativeTimeResampler.resampleNumeric(t, 3)[0]);
    }

    @Test
    void otherNumbersAndCompositeTypesHaveComponents() {
        GenericTrajectory<Integer> i = new GenericTrajectory<>("i", Integer.class);
        i.add(0, 2);
        i.add(10, 4);
        assertArrayEquals(new double[] {2, 3, 4}, RelativeTimeResampler.resampleNumeric(i, 3)[0], 1e-12);

        GenericTrajectory<ColorBlob> b = new GenericTrajectory<>("blob", ColorBlob.class);
        b.add(0, new ColorBlob(0, 10, 100, 0, 100, 200));
        b.add(10, new ColorBlob(10, 30, 200, 255, 100, 0));
        double[][] r = RelativeTimeResampler.resampleNumeric(b, 3);
        assertEquals(List.of("x", "y", "size", "red", "green", "blue"), RelativeTimeResampler.components(ColorBlob.class));
        assertArrayEquals(new double[] {0, 5, 10}, r[0], 1e-12);
        assertArrayEquals(new double[] {10, 20, 30}, r[1], 1e-12);
        assertArrayEquals(new double[] {0, 127.5, 255}, r[3], 1e-12);
        assertArrayEquals(new double[] {200, 100, 0}, r[5], 1e-12);

        GenericTrajectory<Point2dFeature> p = new GenericTrajectory<>("pt", Point2dFeature.class);
        p.add(0, new Point2dFeature(1, 2, 3, Math.PI / 2));
        double[][] q = RelativeTimeResampler.resampleNumeric(p, 2);
        assertEquals(5, q.length);
        assertEquals(0.0, q[3][0], 1e-12); // cos(pi/2)
        assertEquals(1.0, q[4][0], 1e-12); // sin(pi/2)
    }

    @Test
    void categoricalDataTakesTheNearestSampleTheEarlierOnATie() {
        // stamps 0, 10, 20, 30 at 3 points: 0, 15 (tie between 10 and 20: the earlier), 30
        GenericTrajectory<Index> t = new GenericTrajectory<>("idx", Index.class);
        t.add(0, new Index(1));
        t.add(10, new Index(2));
        t.add(20, new Index(3));
        t.add(30, new Index(4));
        assertArrayEquals(new String[] {"1", "2", "4"}, RelativeTimeResampler.resampleCategorical(t, 3));
        // at 5 points: 0, 7.5 (nearer 10), 15 (tie: 10), 22.5 (nearer 20), 30
        assertArrayEquals(new String[] {"1", "2", "2", "3", "4"}, RelativeTimeResampler.resampleCategorical(t, 5));
        assertFalse(RelativeTimeResampler.isNumeric(Index.class));
        assertFalse(RelativeTimeResampler.isNumeric(Action.class));
        assertTrue(RelativeTimeResampler.isNumeric(Double.class));
    }

    @Test
    void emptyCategoricalAndInfiniteDataAreErrors() {
        GenericTrajectory<Double> empty = new GenericTrajectory<>("e", Double.class);
        assertTrue(assertThrows(EventCharacterisationException.class,
                () -> RelativeTimeResampler.resampleNumeric(empty, 3)).getMessage().contains("'e'"));
        GenericTrajectory<Action> a = new GenericTrajectory<>("a", Action.class);
        a.add(0, new Action("lift"));
        assertThrows(EventCharacterisationException.class, () -> RelativeTimeResampler.resampleNumeric(a, 3));
        GenericTrajectory<Float> f = new GenericTrajectory<>("f", Float.class);
        f.add(0, 1f);
        // an infinite value never enters a trajectory, so it never reaches the resampler
        String msg = assertThrows(TrajectoryDataException.class, () -> f.add(5, Float.POSITIVE_INFINITY)).getMessage();
        assertTrue(msg.contains("'f'") && msg.contains("time 5"), msg);
        assertThrows(IllegalArgumentException.class, () -> RelativeTimeResampler.resampleNumeric(
                GenericTrajectory.ofDoubles("x", new long[] {0}, new double[] {1}), 1));
    }
}
