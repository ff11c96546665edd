package macs.ofai.learning.characterisation;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.ObjectInputStream;
import java.io.ObjectOutputStream;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.junit.jupiter.api.Test;

import macs.ofai.learning.parameters.ParameterSource;
import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.data.types.Index;

/**
 * Prototypes of hand-built partitions, against values computed by hand (see each comment).
 *
 * <p>Space "hand": sets a and b in partition 0, c in partition 1, partition 2 empty; begin of
 * application 20 everywhere. Channel "X" (Double) and "Mode" (Index):
 * <pre>
 *        stamps            X               Mode
 *   a    0 10 20 30 40     0 2 | 4 4 8     5 5 | 1 1 2
 *   b    0 10 20 25 40     2 6 | 0 3 6     7 7 | 1 2 2
 *   c    0 20              1   | 9         (none)
 * </pre>
 */
class PrototypeEventCharacteriserTest {

    static ApplicationSpace handBuilt() {
        ApplicationSpace space = new ApplicationSpace("hand");
        space.addTrajectorySet(set("a", new long[] {0, 10, 20, 30, 40}, new double[] {0, 2, 4, 4, 8}, new int[] {5, 5, 1, 1, 2}));
        space.addTrajectorySet(set("b", new long[] {0, 10, 20, 25, 40}, new double[] {2, 6, 0, 3, 6}, new int[] {7, 7, 1, 2, 2}));
        space.addTrajectorySet(set("c", new long[] {0, 20}, new double[] {1, 9}, null));
        return space;
    }

    static TrajectorySet set(String id, long[] times, double[] x, int[] mode) {
        TrajectorySet s = new TrajectorySet(id);
        s.add(GenericTrajectory.ofDoubles("X", times, x));
        if (mode != null) {
            GenericTrajectory<Index> m = new GenericTrajectory<>("Mode", Index.class);
            for (int i = 0; i < times.length; i++) {
                m.add(times[i], new Index(mode[i]));
            }
            s.add(m);
        }
        s.setBeginOfApplication(20);
        s.setEndOfApplication(40);
        return s;
    }

    static LabelPartitioner handPartitioner(ApplicationSpace space) {
        LabelPartitioner p = new LabelPartitioner(Map.of("a", 0, "b", 0, "c", 1), 3,
                Map.of(0, Set.of("X", "Mode"), 1, Set.of("X", "Mode"), 2, Set.of("X")));
        p.partition(space);
        space.addPartitioner("PartitioningModule", p);
        return p;
    }

    static PrototypeEventCharacteriser characterised() {
        ApplicationSpace space = handBuilt();
        LabelPartitioner p = handPartitioner(space);
        PrototypeEventCharacteriser c = new PrototypeEventCharacteriser(3);
        c.characterise(space, p, null);
        return c;
    }

    @Test
    void numericPrototypesAreTheMeanAndPopulationSpreadOnTheRelativeAxis() {
        PrototypeEventCharacteriser c = characterised();
        // PRE of a: stamps 0, 10 -> points 0, 5, 10: 0, 1, 2; of b: 2, 4, 6
        // mean (0+2)/2, (1+4)/2, (2+6)/2 = 1, 2.5, 4; spread |a-b|/2 = 1, 1.5, 2
        NumericPrototype pre = (NumericPrototype) c.prototype(0, "X", Part.PRE).orElseThrow();
        assertArrayEquals(new double[] {1, 2.5, 4}, pre.values(), 1e-12);
        assertArrayEquals(new double[] {1, 1.5, 2}, pre.spreads(), 1e-12);
        assertEquals(2, pre.n());
        assertEquals("java.lang.Double", pre.dataType());
        // POST of a: stamps 20, 30, 40 -> 4, 4, 8; of b: stamps 20, 25, 40, point 30 lies 1/3 of the
        // way from 25 (3) to 40 (6): 0, 4, 6. Mean 2, 4, 7; spread 2, 0, 1
        NumericPrototype post = (NumericPrototype) c.prototype(0, "X", Part.POST).orElseThrow();
        assertArrayEquals(new double[] {2, 4, 7}, post.values(), 1e-12);
        assertArrayEquals(new double[] {2, 0, 1}, post.spreads(), 1e-12);
        // partition 1: c alone, PRE one sample (1) -> constant, spread 0 (not NaN)
        NumericPrototype c1 = (NumericPrototype) c.prototype(1, "X", Part.PRE).orElseThrow();
        assertArrayEquals(new double[] {1, 1, 1}, c1.values());
        assertArrayEquals(new double[] {0, 0, 0}, c1.spreads());
        assertEquals(1, c1.n());
    }

    @Test
    void categoricalPrototypesAreTheModeAndItsFrequency() {
        PrototypeEventCharacteriser c = characterised();
        // POST of a at 20, 30, 40: 1, 1, 2. Of b (stamps 20, 25, 40): 20 -> 1; 30 nearest 25 -> 2; 40 -> 2.
        // point 0: {1, 1} -> 1 (1.0); point 1: {1, 2} tie -> "1" sorts first (0.5); point 2: {2, 2} -> 2 (1.0)
        CategoricalPrototype post = (CategoricalPrototype) c.prototype(0, "Mode", Part.POST).orElseThrow();
        assertArrayEquals(new String[] {"1", "1", "2"}, post.mode());
        assertArrayEquals(new double[] {1, 0.5, 1}, post.frequency());
        assertEquals("macs.ofai.learning.data.types.Index", post.dataType());
        // PRE: a is 5 throughout, b 7: every point a tie, "5" wins at 0.5
        CategoricalPrototype pre = (CategoricalPrototype) c.prototype(0, "Mode", Part.PRE).orElseThrow();
        assertArrayEquals(new String[] {"5", "5", "5"}, pre.mode());
        assertArrayEquals(new double[] {0.5, 0.5, 0.5}, pre.frequency());
    }

    @Test
    void distanceToAPrototype() {
        PrototypeEventCharacteriser c = characterised();
        // PRE at the mean plus one spread at each point (2, 4, 6 at 0, 5, 10): one spread off on average
        TrajectorySet off = set("new", new long[] {0, 5, 10, 20, 30, 40}, new double[] {2, 4, 6, 2, 4, 7},
                new int[] {5, 5, 5, 1, 2, 2});
        assertEquals(1.0, c.distance(off, 0, "X", Part.PRE), 1e-12);
        // POST exactly the mean (2, 4, 7 at 20, 30, 40): 0, although the middle spread is 0
        assertEquals(0.0, c.distance(off, 0, "X", Part.POST), 1e-12);
        // Mode POST 1, 2, 2 against modes 1, 1, 2: one point of three differs
        assertEquals(1.0 / 3, c.distance(off, 0, "Mode", Part.POST), 1e-12);
        // off by 1 where the spread is 0: the floor (1e-3 * mean spread 1) makes it large, not infinite
        TrajectorySet bump = set("bump", new long[] {0, 10, 20, 30, 40}, new double[] {0, 0, 2, 5, 7}, null);
        double d = c.distance(bump, 0, "X", Part.POST);
        assertEquals(Math.sqrt(1e6 / 3), d, 1e-6);
        assertThrows(java.util.NoSuchElementException.class, () -> c.distance(off, 2, "X", Part.PRE));
        TrajectorySet lacking = set("lacking", new long[] {0, 20}, new double[] {1, 1}, null);
        assertThrows(EventCharacterisationException.class, () -> c.distance(lacking, 0, "Mode", Part.PRE));
        GenericTrajectory<Double> noPre = GenericTrajectory.ofDoubles("X", new long[] {20, 30}, new double[] {1, 1});
        noPre.setBeginOfApplication(20);
        assertThrows(EventCharacterisationException.class,
                () -> c.prototype(0, "X", Part.PRE).orElseThrow().distance(noPre));
    }

    @Test
    void skipsWhatCannotBeDescribedAndSaysSo() {
        PrototypeEventCharacteriser c = characterised();
        // partition 2 is empty; partition 1's member c lacks "Mode"
        assertTrue(c.prototype(2, "X", Part.PRE).isEmpty());
        assertTrue(c.prototype(1, "Mode", Part.POST).isEmpty());
        List<String> notes = c.getNotes();
        assertTrue(notes.contains("partition 2 has no member TrajectorySet: not characterised"), notes.toString());
        assertTrue(notes.contains("partition 1, channel 'Mode': missing in TrajectorySets [c]"), notes.toString());
        assertTrue(notes.contains("partition 1, channel 'Mode', POST: no member has data, no prototype"), notes.toString());
        // 2 channels x 2 parts in partition 0, X x 2 parts in partition 1
        assertEquals(6, c.getPrototypes().size());
        for (TrajectoryPrototype p : c.getPrototypes()) {
            if (p instanceof NumericPrototype n) {
                for (double[] row : n.mean()) {
                    for (double v : row) {
                        assertTrue(Double.isFinite(v));
                    }
                }
            }
        }
        assertEquals(Set.of("Mode", "X"), c.getCharacterisedChannels());
    }

    @Test
    void aChannelMissingInSomeMembersIsMadeOfTheOthers() {
        ApplicationSpace space = handBuilt();
        LabelPartitioner p = new LabelPartitioner(Map.of("a", 0, "b", 0, "c", 0), 1, Map.of(0, Set.of("Mode")));
        p.partition(space);
        PrototypeEventCharacteriser c = new PrototypeEventCharacteriser(3);
        c.characterise(space, p, null);
        assertEquals(2, c.prototype(0, "Mode", Part.POST).orElseThrow().n());
        assertEquals(List.of("partition 0, channel 'Mode': missing in TrajectorySets [c]"), c.getNotes());
    }

    @Test
    void channelsComeFromTheChannelExtractorWhereOneIsGiven() {
        ApplicationSpace space = handBuilt();
        LabelPartitioner p = handPartitioner(space);
        ChannelExtractor x = new FixedChannelExtractor(ChannelExtractor.Type.OUTCOME, 3, Map.of(0, Set.of("Mode")));
        space.addChannelExtractor("RelevantSensorChannelExtractionModule", x);
        PrototypeEventCharacteriser c = new PrototypeEventCharacteriser(3);
        c.characterise(space, p, x);
        assertEquals(Set.of("Mode"), c.getCharacterisedChannels());
        assertTrue(c.prototype(0, "X", Part.PRE).isEmpty());
        Provenance prov = c.getProvenance();
        assertEquals(new Provenance("hand", "PartitioningModule", LabelPartitioner.class.getName(), "POST",
                "RelevantSensorChannelExtractionModule", FixedChannelExtractor.class.getName(), "OUTCOME", 3, 3), prov);
        assertTrue(c.getNotes().contains("partition 1 has no relevant channel: not characterised"), c.getNotes().toString());

        ChannelExtractor wrong = new FixedChannelExtractor(ChannelExtractor.Type.OUTCOME, 2, Map.of());
        String msg = assertThrows(EventCharacterisationException.class, () -> c.characterise(space, p, wrong)).getMessage();
        assertTrue(msg.contains("2 partitions") && msg.contains("has 3"), msg);
        assertEquals(Set.of("Mode"), c.getCharacterisedChannels(), "a failed characterisation replaces nothing");
    }

    @Test
    void inconsistentInputIsAClearError() {
        ApplicationSpace space = handBuilt();
        LabelPartitioner p = handPartitioner(space);
        space.removeTrajectorySet("b");
        PrototypeEventCharacteriser c = new PrototypeEventCharacteriser(3);
        String msg = assertThrows(EventCharacterisationException.class, () -> c.characterise(space, p, null)).getMessage();
        assertTrue(msg.contains("'b'") && msg.contains("partition 0"), msg);
        assertFalse(c.isCharacterised());
        assertThrows(IllegalStateException.class, c::getProvenance);

        ApplicationSpace mixed = handBuilt();
        TrajectorySet b = mixed.getTrajectorySet("b");
        GenericTrajectory<Index> wrongType = new GenericTrajectory<>("X", Index.class);
        wrongType.add(0, new Index(1));
        b.add(wrongType);
        LabelPartitioner q = handPartitioner(mixed);
        msg = assertThrows(EventCharacterisationException.class, () -> c.characterise(mixed, q, null)).getMessage();
        assertTrue(msg.contains("channel 'X'") && msg.contains("'a'") && msg.contains("'b'"), msg);
        assertThrows(IllegalArgumentException.class, () -> new PrototypeEventCharacteriser(1));
    }

    @Test
    void resolutionIsAParameter() {
        assertEquals(8, PrototypeEventCharacteriser.from(ParameterSource.of(Map.of("Resolution", " 8"))).getResolution());
        assertEquals(PrototypeEventCharacteriser.DEFAULT_RESOLUTION,
                PrototypeEventCharacteriser.from(ParameterSource.of(Map.of())).getResolution());
        assertEquals("parameter Resolution: 'x' is not an integer", assertThrows(IllegalArgumentException.class,
                () -> PrototypeEventCharacteriser.from(ParameterSource.of(Map.of("Resolution", "x")))).getMessage());
        assertTrue(assertThrows(IllegalArgumentException.class,
                () -> PrototypeEventCharacteriser.from(ParameterSource.of(Map.of("Resolution", "1")))).getMessage()
                .startsWith("parameter Resolution: 1 outside"));
    }

    @Test
    void crossesRmiByValue() throws Exception {
        PrototypeEventCharacteriser c = characterised();
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (ObjectOutputStream out = new ObjectOutputStream(bytes)) {
            out.writeObject(c);
        }
        try (ObjectInputStream in = new ObjectInputStream(new ByteArrayInputStream(bytes.toByteArray()))) {
            PrototypeEventCharacteriser back = (PrototypeEventCharacteriser) in.readObject();
            assertEquals(c, back);
            assertArrayEquals(new double[] {1, 2.5, 4},
                    ((NumericPrototype) back.prototype(0, "X", Part.PRE).orElseThrow()).values(), 1e-12);
        }
    }
}
