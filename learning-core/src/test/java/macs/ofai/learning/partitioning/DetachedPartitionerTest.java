package macs.ofai.learning.partitioning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.ObjectInputStream;
import java.io.ObjectOutputStream;

import org.junit.jupiter.api.Test;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.demo.DemoData;

/**
 * A GraphPartitioner sent without its Clusterers' trajectories (issue 26 item 2, DESIGN 9): it keeps
 * its DSGs, members and assignments, refuses to compare, and once attached to the space again
 * answers every query as the original does; its serial form is a fraction of the original's.
 */
class DetachedPartitionerTest {

    private static byte[] serialise(Object o) throws Exception {
        ByteArrayOutputStream b = new ByteArrayOutputStream();
        try (ObjectOutputStream out = new ObjectOutputStream(b)) {
            out.writeObject(o);
        }
        return b.toByteArray();
    }

    private static Object read(byte[] b) throws Exception {
        try (ObjectInputStream in = new ObjectInputStream(new ByteArrayInputStream(b))) {
            return in.readObject();
        }
    }

    @Test
    void detachedItKeepsWhatItLearnedAndAttachedItAnswersAsBefore() throws Exception {
        ApplicationSpace space = DemoData.actionA();
        GraphPartitioner p = new GraphPartitioner();
        p.partition(space);
        byte[] whole = serialise(p);
        byte[] light = serialise(p.detached());
        assertTrue(light.length * 2 < whole.length, "detached " + light.length + " bytes, whole " + whole.length);
        GraphPartitioner d = (GraphPartitioner) read(light);
        assertEquals(p.getNumberOfPartitions(), d.getNumberOfPartitions());
        for (int k = 0; k < p.getNumberOfPartitions(); k++) {
            assertEquals(p.getMembers(k), d.getMembers(k));
            assertEquals(p.getRelevantChannels(k), d.getRelevantChannels(k));
        }
        assertEquals(p, d, "equal but for the trajectories");
        TrajectorySet s = space.getTrajectorySet("ts00");
        IllegalStateException e = assertThrows(IllegalStateException.class, () -> d.query(s));
        assertTrue(e.getMessage().contains("attach"), e.getMessage());
        GraphPartitioner a = d.attach(space);
        for (TrajectorySet t : space.getTrajectorySets()) {
            assertEquals(p.query(t), a.query(t), t.getID());
            assertEquals(p.partitionOf(t), a.partitionOf(t), t.getID());
        }
        ApplicationSpace lacking = new ApplicationSpace(DemoData.SPACE);
        lacking.addTrajectorySet(s);
        IllegalArgumentException missing = assertThrows(IllegalArgumentException.class, () -> d.attach(lacking));
        assertTrue(missing.getMessage().contains("has no TrajectorySet 'ts01'"), missing.getMessage());
    }
}
