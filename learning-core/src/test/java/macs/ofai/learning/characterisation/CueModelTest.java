package macs.ofai.learning.characterisation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.Set;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.channelExtraction.GraphChannelExtractor;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.eventCharacteriser.EventCharacteriserReaderFactory;
import macs.ofai.learning.io.eventCharacteriser.EventCharacteriserWriterFactory;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Cue events of a constructed space whose answers are known: 20 sets of outcome 0 see "Range"
 * near 0.2 before the behaviour, 30 of outcome 1 and 10 of outcome 2 see it near 3 alike (their
 * cue cannot tell them apart), and "Noise" is noise everywhere.
 */
class CueModelTest {
    @TempDir
    Path dir;

    static TrajectorySet set(String id, double range, double noise) {
        TrajectorySet s = new TrajectorySet(id);
        long[] t = {0, 10, 20, 30, 40};
        s.add(GenericTrajectory.ofDoubles("Range", t, new double[] {range, range, range, 0, 0}));
        s.add(GenericTrajectory.ofDoubles("Noise", t, new double[] {noise, noise, noise, noise, noise}));
        s.setBeginOfApplication(20);
        s.setEndOfApplication(40);
        return s;
    }

    static ApplicationSpace space(Map<String, Integer> labels) {
        Random r = new Random(7);
        ApplicationSpace space = new ApplicationSpace("cues");
        for (int i = 0; i < 60; i++) {
            int outcome = i < 20 ? 0 : i < 50 ? 1 : 2;
            double range = (outcome == 0 ? 0.2 : 3.0) + 0.05 * r.nextGaussian();
            String id = String.format("s%02d", i);
            space.addTrajectorySet(set(id, range, r.nextGaussian()));
            labels.put(id, outcome);
        }
        return space;
    }

    static PrototypeEventCharacteriser characterised(ApplicationSpace space, Map<String, Integer> labels) {
        LabelPartitioner p = new LabelPartitioner(labels, 3,
                Map.of(0, Set.of("Range"), 1, Set.of("Range"), 2, Set.of("Range")));
        p.partition(space);
        space.addPartitioner("PartitioningModule", p);
        GraphChannelExtractor cues = new GraphChannelExtractor(ChannelExtractor.Type.CUE);
        cues.restore(List.of(Set.of("Range"), Set.of("Range"), Set.of("Range")));
        PrototypeEventCharacteriser c = new PrototypeEventCharacteriser(8);
        c.characterise(space, p, cues);
        return c;
    }

    @Test
    void outcomesWithOneCueShareACueEventWithTheirFrequencies() {
        Map<String, Integer> labels = new HashMap<>();
        ApplicationSpace space = space(labels);
        CueModel m = characterised(space, labels).getCueModel().orElseThrow();
        assertEquals(2, m.getEvents().size(), m.getEvents().toString());
        CueModel.CueEvent near = m.eventOf(0);
        CueModel.CueEvent far = m.eventOf(1);
        assertEquals(Map.of(0, 20), near.outcomes());
        assertEquals(Map.of(1, 30, 2, 10), far.outcomes(), "outcomes 1 and 2 cannot be told apart by their cue");
        assertEquals(far, m.eventOf(2));
        assertEquals(0.25, far.frequency(2), 1e-12);

        CueModel.Answer close = m.answer(set("new1", 0.21, 0));
        assertEquals(0, close.outcome());
        assertFalse(close.unknown());
        assertTrue(close.confidence() > 0.99, close.toString());
        CueModel.Answer open = m.answer(set("new2", 2.98, 0));
        assertEquals(1, open.outcome());
        assertEquals(0.75, open.confidence(), 0.02, "the frequency of outcome 1 after that cue");
        assertEquals(0.25, open.outcomes().get(2), 0.02);
        assertEquals(40, open.event().support());
    }

    @Test
    void aViewFarFromEveryPrototypeIsAnUnknownSituation() {
        Map<String, Integer> labels = new HashMap<>();
        CueModel m = characterised(space(labels), labels).getCueModel().orElseThrow();
        CueModel.Answer a = m.answer(set("odd", 40.0, 0));
        assertTrue(a.unknown(), a.toString());
        assertFalse(m.answer(set("usual", 3.0, 0)).unknown());
    }

    @Test
    void theCueModelIsStoredAndReadBackEqual() throws Exception {
        Map<String, Integer> labels = new HashMap<>();
        ApplicationSpace space = space(labels);
        PrototypeEventCharacteriser c = characterised(space, labels);
        assertNotNull(c.getCueModel().orElse(null));
        Path file = dir.resolve("c.xml");
        EventCharacteriserWriterFactory.write(c, file);
        assertTrue(Files.readString(file).contains("<CueModel"));
        EventCharacteriser back = EventCharacteriserReaderFactory.read(file, space);
        assertEquals(c, back);
        assertEquals(c.getCueModel().get().answer(set("x", 1.0, 0)),
                ((PrototypeEventCharacteriser) back).getCueModel().get().answer(set("x", 1.0, 0)));
    }

    @Test
    void noCueModelOnOutcomeChannels() {
        Map<String, Integer> labels = new HashMap<>();
        ApplicationSpace space = space(labels);
        LabelPartitioner p = new LabelPartitioner(labels, 3, Map.of(0, Set.of("Range"), 1, Set.of("Range"), 2, Set.of("Range")));
        p.partition(space);
        PrototypeEventCharacteriser c = new PrototypeEventCharacteriser(8);
        c.characterise(space, p, null);
        assertTrue(c.getCueModel().isEmpty());
    }
}
