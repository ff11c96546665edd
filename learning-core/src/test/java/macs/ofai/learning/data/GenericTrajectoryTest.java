package macs.ofai.learning.data;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.ObjectInputStream;
import java.io.ObjectOutputStream;

import org.junit.jupiter.api.Test;

import macs.ofai.learning.data.types.Action;
import macs.ofai.learning.data.types.Index;

/** The methods of spec 2.2.2 and 2.2.3, and the rules of DESIGN 2. */
class GenericTrajectoryTest {

    static GenericTrajectory<Double> t() {
        // stamps 100..600, application 300..500
        GenericTrajectory<Double> t = GenericTrajectory.ofDoubles("IR sensor 6",
                new long[] {100, 200, 300, 400, 500, 600}, new double[] {1, 2, 3, 4, 5, 6});
        t.setBeginOfApplication(300);
        t.setEndOfApplication(500);
        return t;
    }

    @Test
    void phases() {
        GenericTrajectory<Double> t = t();
        assertArrayEquals(new long[] {100, 200}, t.getPreApplicationTrajectory().times());
        assertArrayEquals(new long[] {300, 400, 500}, t.getApplicationTrajectory().times());
        assertArrayEquals(new long[] {300, 400, 500, 600}, t.getPostApplicationTrajectory().times());
        assertArrayEquals(new double[] {3, 4, 5, 6}, t.getPostApplicationTrajectory().doubleValues());
        assertEquals(300, t.getPostApplicationTrajectory().getBeginOfApplication());
        assertEquals(t, Part.COMPLETE.select(t));
        assertEquals(t.getApplicationTrajectory(), Part.DURING.select(t));
        // markers between stamps
        t.setBeginOfApplication(250);
        t.setEndOfApplication(450);
        assertArrayEquals(new long[] {300, 400}, t.getApplicationTrajectory().times());
        assertArrayEquals(new long[] {100, 200}, t.getPreApplicationTrajectory().times());
        // a begin after the last stamp: all is before
        t.setBeginOfApplication(1000);
        t.setEndOfApplication(2000);
        assertEquals(6, t.getPreApplicationTrajectory().size());
        assertEquals(0, t.getPostApplicationTrajectory().size());
    }

    @Test
    void absoluteAndRelativeMarkers() {
        GenericTrajectory<Double> t = t();
        assertEquals(100, t.getAbsoluteBegin());
        assertEquals(600, t.getAbsoluteEnd());
        assertEquals(0.4, t.getRelativeBeginOfApplication(), 1e-12);
        assertEquals(0.8, t.getRelativeEndOfApplication(), 1e-12);
        t.setRelativeBeginOfApplication(0.1);
        t.setRelativeEndOfApplication(1.0);
        assertEquals(150, t.getBeginOfApplication());
        assertEquals(600, t.getEndOfApplication());
        assertThrows(IllegalArgumentException.class, () -> t.setRelativeBeginOfApplication(1.5));
        GenericTrajectory<Double> one = GenericTrajectory.ofDoubles("x", new long[] {5}, new double[] {1});
        assertThrows(IllegalStateException.class, () -> one.setRelativeEndOfApplication(0.5));
        // unset markers: the whole trajectory is the application
        GenericTrajectory<Double> plain = GenericTrajectory.ofDoubles("x", new long[] {5, 9}, new double[] {1, 2});
        assertEquals(5, plain.getBeginOfApplication());
        assertEquals(9, plain.getEndOfApplication());
    }

    @Test
    void stampsMustStrictlyIncreaseAndNaNIsRefused() {
        GenericTrajectory<Double> t = new GenericTrajectory<>("x", Double.class);
        t.addDouble(10, 1);
        TrajectoryDataException equal = assertThrows(TrajectoryDataException.class, () -> t.addDouble(10, 2));
        assertTrue(equal.getMessage().contains("repeats"), equal.getMessage());
        TrajectoryDataException falling = assertThrows(TrajectoryDataException.class, () -> t.addDouble(5, 2));
        assertTrue(falling.getMessage().contains("falls behind"), falling.getMessage());
        assertThrows(TrajectoryDataException.class, () -> t.addDouble(20, Double.NaN));
        assertEquals(1, t.size());
        GenericTrajectory<Index> ix = new GenericTrajectory<>("i", Index.class);
        assertThrows(TrajectoryDataException.class, () -> ix.add(1, null));
        assertThrows(IllegalStateException.class, () -> ix.addDouble(1, 1.0));
    }

    @Test
    void genericDataAndEquality() {
        GenericTrajectory<Action> a = new GenericTrajectory<>("Behaviour A", Action.class);
        a.add(0, new Action("idle"));
        a.add(10, new Action("lift"));
        assertEquals(new Action("lift"), a.getData(1));
        GenericTrajectory<Action> b = a.copy();
        assertEquals(a, b);
        b.setEndOfApplication(5);
        assertNotEquals(a, b);
        assertEquals(Double.valueOf(2), t().getData(1));
    }

    @Test
    void serialisationRoundTripsAndChecksWhatItReads() throws Exception {
        GenericTrajectory<Double> t = t();
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (ObjectOutputStream out = new ObjectOutputStream(bytes)) {
            out.writeObject(t);
        }
        try (ObjectInputStream in = new ObjectInputStream(new ByteArrayInputStream(bytes.toByteArray()))) {
            assertEquals(t, in.readObject());
        }
    }

    @Test
    void trajectorySetSharesOneApplication() {
        TrajectorySet s = new TrajectorySet("trial 1");
        s.add(t());
        GenericTrajectory<Double> other = GenericTrajectory.ofDoubles("IR sensor 7", new long[] {0, 1000}, new double[] {0, 1});
        s.add(other);
        assertEquals(300, other.getBeginOfApplication());
        GenericTrajectory<Double> disagreeing = GenericTrajectory.ofDoubles("IR sensor 8", new long[] {0, 1}, new double[] {0, 1});
        disagreeing.setBeginOfApplication(7);
        TrajectoryDataException e = assertThrows(TrajectoryDataException.class, () -> s.add(disagreeing));
        assertTrue(e.getMessage().contains("IR sensor 8") && e.getMessage().contains("trial 1"), e.getMessage());
        s.setBeginOfApplication(400);
        s.getTrajectories().forEach(x -> assertEquals(400, x.getBeginOfApplication()));
        // relative to the span of the whole set (0..1000)
        s.setRelativeEndOfApplication(0.9);
        s.getTrajectories().forEach(x -> assertEquals(900, x.getEndOfApplication()));
        assertEquals(0.4, s.getRelativeBeginOfApplication(), 1e-12);
    }

    @Test
    void slicesAreCopiesThatGrowOnTheirOwn() {
        GenericTrajectory<Double> t = t();
        GenericTrajectory<Double> post = t.getPostApplicationTrajectory();
        post.addDouble(700, 7);
        t.addDouble(650, 6.5);
        assertArrayEquals(new long[] {300, 400, 500, 600, 700}, post.times());
        assertArrayEquals(new double[] {3, 4, 5, 6, 7}, post.doubleValues());
        assertArrayEquals(new long[] {100, 200, 300, 400, 500, 600, 650}, t.times());
        assertEquals("IR sensor 6", post.getID());
        assertEquals(t.copy(), t);

        GenericTrajectory<Action> a = new GenericTrajectory<>("behaviour", Action.class);
        a.add(10, new Action("lift"));
        a.add(20, new Action("push"));
        a.add(30, new Action("drive"));
        a.setBeginOfApplication(20);
        GenericTrajectory<Action> pre = a.getPreApplicationTrajectory();
        pre.add(15, new Action("wait"));
        assertEquals(2, pre.size());
        assertEquals(3, a.size());
        assertEquals(new Action("wait"), pre.getData(1));
        assertEquals(15, pre.getTime(1));
        assertEquals(0, a.slice(3, 3).size());
    }
}
