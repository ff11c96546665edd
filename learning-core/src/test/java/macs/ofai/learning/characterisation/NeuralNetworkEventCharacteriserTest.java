package macs.ofai.learning.characterisation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.ObjectInputStream;
import java.io.ObjectOutputStream;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.junit.jupiter.api.Test;

import macs.ofai.learning.parameters.ParameterSource;
import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.data.types.Index;

/**
 * The network on {@link SyntheticBehaviour}: it must find the cue where the outcome depends on it,
 * and stay at chance where it does not.
 */
class NeuralNetworkEventCharacteriserTest {
    static final Map<Integer, Set<String>> RELEVANT = Map.of(0, Set.of(SyntheticBehaviour.OUTCOME),
            1, Set.of(SyntheticBehaviour.OUTCOME));

    static LabelPartitioner labels(ApplicationSpace space) {
        LabelPartitioner p = new LabelPartitioner(SyntheticBehaviour.LABEL, 2, RELEVANT);
        p.partition(space);
        return p;
    }

    static ChannelExtractor cues(String... channels) {
        return new FixedChannelExtractor(ChannelExtractor.Type.CUE, 2, Map.of(0, Set.of(channels), 1, Set.of(channels)));
    }

    @Test
    void predictsTheOutcomeFromACueChannel() {
        ApplicationSpace space = SyntheticBehaviour.generate(42, 400, true);
        LabelPartitioner p = labels(space);
        NeuralNetworkEventCharacteriser c = new NeuralNetworkEventCharacteriser();
        c.characterise(space, p, null); // no cue channels given: every numeric channel
        assertEquals(List.of(SyntheticBehaviour.CUE, SyntheticBehaviour.DISTRACTOR, SyntheticBehaviour.OUTCOME),
                c.getInputChannels());
        assertEquals(100, c.getTestSize(), "a quarter of each partition held out");
        double accuracy = c.getTestAccuracy().orElseThrow();
        assertTrue(accuracy >= 0.9, "held-out accuracy " + accuracy);

        NeuralNetworkEventCharacteriser onlyCue = new NeuralNetworkEventCharacteriser();
        onlyCue.characterise(space, p, cues(SyntheticBehaviour.CUE));
        assertEquals(List.of(SyntheticBehaviour.CUE), onlyCue.getInputChannels());
        assertTrue(onlyCue.getTestAccuracy().orElseThrow() >= 0.9, "held-out accuracy " + onlyCue.getTestAccuracy());

        // new recordings from the same behaviour (another seed): predicted from their cue alone
        ApplicationSpace fresh = SyntheticBehaviour.generate(4242, 100, true);
        int correct = 0;
        for (TrajectorySet s : fresh.getTrajectorySets()) {
            Prediction pr = onlyCue.predict(s);
            assertEquals(1.0, pr.probability(0) + pr.probability(1), 1e-12);
            correct += pr.partition() == p.partitionOf(s) ? 1 : 0;
        }
        assertTrue(correct >= 90, correct + " of 100 fresh sets predicted");
    }

    /**
     * The outcome is a fair coin independent of every channel's pre-application phase, so each
     * held-out prediction is right with probability exactly 1/2 whatever the network learned, and
     * the number right of N ≈ 200 held-out sets (a quarter of each partition's, rounded down) is Binomial(200, 1/2): mean 100, standard deviation
     * sqrt(200 · 1/4) ≈ 7.07, i.e. accuracy 0.5 ± 0.035. The band [0.35, 0.65] is ±4.2 standard
     * deviations: a correct implementation leaves it with probability about 3·10⁻⁵, one that leaks
     * the label or evaluates on training sets leaves it at once. The majority rate of the held-out
     * sets is itself 0.5 ± 0.035, so accuracy lies within 0.15 of it as well.
     */
    @Test
    void staysAtChanceWhereTheOutcomeDoesNotDependOnTheCue() {
        ApplicationSpace space = SyntheticBehaviour.generate(7, 800, false);
        LabelPartitioner p = labels(space);
        NeuralNetworkEventCharacteriser c = new NeuralNetworkEventCharacteriser();
        c.characterise(space, p, null);
        int ones = p.getMembers(1).size();
        assertEquals((800 - ones) / 4 + ones / 4, c.getTestSize(), "a quarter of each partition, rounded down");
        assertTrue(c.getTestSize() >= 199);
        double accuracy = c.getTestAccuracy().orElseThrow();
        double majority = c.getMajorityRate().orElseThrow();
        assertTrue(accuracy >= 0.35 && accuracy <= 0.65, "held-out accuracy " + accuracy);
        assertTrue(Math.abs(accuracy - majority) <= 0.15, "accuracy " + accuracy + ", majority " + majority);
        assertTrue(majority >= 0.5 && majority <= 0.65, "majority " + majority);
    }

    @Test
    void aCueTheOutcomeDoesNotDependOnGivesChance() {
        // outcome depends on "Cue", but the network is only given "Distractor"
        ApplicationSpace space = SyntheticBehaviour.generate(42, 800, true);
        NeuralNetworkEventCharacteriser c = new NeuralNetworkEventCharacteriser(
                NeuralNetworkSettings.DEFAULT.withCueChannels(List.of(SyntheticBehaviour.DISTRACTOR)));
        c.characterise(space, labels(space), null);
        double accuracy = c.getTestAccuracy().orElseThrow();
        assertTrue(accuracy >= 0.35 && accuracy <= 0.65, "held-out accuracy " + accuracy);
    }

    @Test
    void isDeterministic() {
        ApplicationSpace space = SyntheticBehaviour.generate(42, 120, true);
        LabelPartitioner p = labels(space);
        NeuralNetworkEventCharacteriser a = new NeuralNetworkEventCharacteriser();
        NeuralNetworkEventCharacteriser b = new NeuralNetworkEventCharacteriser();
        a.characterise(space, p, null);
        b.characterise(space, p, null);
        assertEquals(a, b);
        assertEquals(a.getModel().testSetIDs(), b.getModel().testSetIDs());
        // the split is stratified by ID order: within each partition positions 3, 7, 11, ... are held out
        NeuralNetworkEventCharacteriser other = new NeuralNetworkEventCharacteriser(
                NeuralNetworkSettings.DEFAULT.withSeed(2));
        other.characterise(space, p, null);
        assertEquals(a.getModel().testSetIDs(), other.getModel().testSetIDs());
        assertFalse(a.getModel().network().equals(other.getModel().network()));
    }

    @Test
    void theSplitHoldsOutEveryKthSetOfEachPartition() {
        ApplicationSpace space = SyntheticBehaviour.generate(42, 40, true);
        LabelPartitioner p = labels(space);
        NeuralNetworkEventCharacteriser c = new NeuralNetworkEventCharacteriser();
        c.characterise(space, p, null);
        Map<Integer, Integer> position = new HashMap<>();
        List<String> expected = new java.util.ArrayList<>();
        for (TrajectorySet s : space.getTrajectorySets()) {
            int i = position.merge(p.partitionOf(s), 1, Integer::sum) - 1;
            if (i % 4 == 3) {
                expected.add(s.getID());
            }
        }
        assertEquals(expected, c.getModel().testSetIDs());
        assertEquals(40 - expected.size(), c.getModel().trainingSize());
    }

    @Test
    void skipsUnusableChannelsAndSaysSo() {
        ApplicationSpace space = SyntheticBehaviour.generate(42, 200, true);
        // "Sparse" exists in only one set; the label channel has no pre-application samples
        GenericTrajectory<Double> sparse = GenericTrajectory.ofDoubles("Sparse", new long[] {0, 10}, new double[] {1, 2});
        space.getTrajectorySet("ts0000").add(sparse);
        LabelPartitioner p = labels(space);
        NeuralNetworkEventCharacteriser c = new NeuralNetworkEventCharacteriser();
        c.characterise(space, p, cues(SyntheticBehaviour.CUE, "Sparse", SyntheticBehaviour.LABEL));
        assertEquals(List.of(SyntheticBehaviour.CUE), c.getInputChannels());
        List<String> notes = c.getNotes();
        assertTrue(notes.stream().anyMatch(n -> n.startsWith("cue channel 'Sparse' missing in TrajectorySets [ts0001")),
                notes.toString());
        assertTrue(notes.contains("cue channel 'Outcome Index' holds the categorical type "
                + Index.class.getName() + ": not used"), notes.toString());
        assertTrue(c.getTestAccuracy().orElseThrow() >= 0.9);

        // a set without the cue channel cannot be predicted: a clear error, not a guess
        TrajectorySet lacking = new TrajectorySet("lacking");
        lacking.add(GenericTrajectory.ofDoubles(SyntheticBehaviour.DISTRACTOR, new long[] {0}, new double[] {0}));
        String msg = assertThrows(EventCharacterisationException.class, () -> c.predict(lacking)).getMessage();
        assertTrue(msg.contains("'lacking'") && msg.contains("'Cue'"), msg);
    }

    @Test
    void refusesWhatItCannotLearn() {
        ApplicationSpace space = SyntheticBehaviour.generate(42, 60, true);
        LabelPartitioner p = labels(space);
        // a categorical channel named explicitly
        NeuralNetworkEventCharacteriser categorical = new NeuralNetworkEventCharacteriser(
                NeuralNetworkSettings.DEFAULT.withCueChannels(List.of(SyntheticBehaviour.LABEL)));
        String msg = assertThrows(EventCharacterisationException.class,
                () -> categorical.characterise(space, p, null)).getMessage();
        assertTrue(msg.contains("CueChannels") && msg.contains("'Outcome Index'") && msg.contains("categorical"), msg);
        assertFalse(categorical.isCharacterised());
        // no usable channel at all
        NeuralNetworkEventCharacteriser none = new NeuralNetworkEventCharacteriser(
                NeuralNetworkSettings.DEFAULT.withCueChannels(List.of("No such channel")));
        msg = assertThrows(EventCharacterisationException.class, () -> none.characterise(space, p, null)).getMessage();
        assertTrue(msg.contains("no usable cue channel"), msg);
        // every labelled set in one partition
        LabelPartitioner one = new LabelPartitioner(Map.of("ts0000", 0, "ts0001", 0), 2, RELEVANT);
        one.partition(space);
        msg = assertThrows(EventCharacterisationException.class,
                () -> new NeuralNetworkEventCharacteriser().characterise(space, one, null)).getMessage();
        assertTrue(msg.contains("at least two partitions"), msg);
        // a channel that changes type between sets
        ApplicationSpace mixed = SyntheticBehaviour.generate(42, 60, true);
        GenericTrajectory<Index> wrong = new GenericTrajectory<>(SyntheticBehaviour.CUE, Index.class);
        wrong.add(0, new Index(1));
        mixed.getTrajectorySet("ts0005").add(wrong);
        msg = assertThrows(EventCharacterisationException.class,
                () -> new NeuralNetworkEventCharacteriser().characterise(mixed, labels(mixed), null)).getMessage();
        assertTrue(msg.contains("channel 'Cue'") && msg.contains("'ts0005'"), msg);
    }

    @Test
    void anEmptyPartitionAndAConstantChannelGiveNoNaN() {
        ApplicationSpace space = SyntheticBehaviour.generate(42, 120, true);
        for (TrajectorySet s : space.getTrajectorySets()) {
            s.add(GenericTrajectory.ofDoubles("Constant", new long[] {0, 100, 199}, new double[] {1, 1, 1}));
        }
        // three partitions, the third without a member: the network still has an output for it
        LabelPartitioner p = new LabelPartitioner(SyntheticBehaviour.LABEL, 3, RELEVANT);
        p.partition(space);
        NeuralNetworkEventCharacteriser c = new NeuralNetworkEventCharacteriser(NeuralNetworkSettings
                .DEFAULT.withCueChannels(List.of(SyntheticBehaviour.CUE, "Constant")));
        c.characterise(space, p, null);
        assertEquals(3, c.getModel().network().getOutputs());
        double[] scale = c.getModel().featureScale();
        assertEquals(List.of("Constant", SyntheticBehaviour.CUE), c.getInputChannels());
        for (int i = 0; i < 16; i++) { // the constant channel's features (it sorts first): left unscaled
            assertEquals(1.0, scale[i], "feature " + i);
        }
        for (TrajectorySet s : space.getTrajectorySets()) {
            Prediction pr = c.predict(s);
            double sum = 0;
            for (double q : pr.probabilities()) {
                assertTrue(Double.isFinite(q) && q >= 0, pr.toString());
                sum += q;
            }
            assertEquals(1.0, sum, 1e-12);
            assertTrue(pr.partition() < 2, "the empty partition is never the most probable: " + pr);
        }
        assertTrue(c.getTestAccuracy().orElseThrow() >= 0.9, c.getTestAccuracy().toString());
    }

    @Test
    void setsInNoPartitionTakeNoPart() {
        ApplicationSpace space = SyntheticBehaviour.generate(42, 100, true);
        Map<String, Integer> fixed = new HashMap<>();
        LabelPartitioner full = labels(space);
        int i = 0;
        for (TrajectorySet s : space.getTrajectorySets()) {
            if (i++ % 10 != 0) { // every tenth set unknown
                fixed.put(s.getID(), full.partitionOf(s));
            }
        }
        LabelPartitioner partial = new LabelPartitioner(fixed, 2, RELEVANT);
        partial.partition(space);
        NeuralNetworkEventCharacteriser c = new NeuralNetworkEventCharacteriser();
        c.characterise(space, partial, null);
        assertTrue(c.getNotes().contains("10 TrajectorySet(s) in no partition: not used"), c.getNotes().toString());
        assertEquals(90, c.getModel().trainingSize() + c.getTestSize());
    }

    @Test
    void settingsAreParsedByParameterName() {
        Map<String, String> config = Map.of("HiddenUnits", " 4 ", "CueChannels", "Cue, Distractor", "Seed", "9",
                "TestFraction", "0.5");
        NeuralNetworkSettings s = NeuralNetworkSettings.from(ParameterSource.of(config));
        assertEquals(4, s.hiddenUnits());
        assertEquals(List.of("Cue", "Distractor"), s.cueChannels());
        assertEquals(9, s.seed());
        assertEquals(0.5, s.testFraction());
        assertEquals(NeuralNetworkSettings.DEFAULT.resolution(), s.resolution());
        String msg = assertThrows(IllegalArgumentException.class,
                () -> NeuralNetworkSettings.from(ParameterSource.of(Map.of("Epochs", "many")))).getMessage();
        assertEquals("parameter Epochs: 'many' is not an integer", msg);
        msg = assertThrows(IllegalArgumentException.class,
                () -> NeuralNetworkSettings.from(ParameterSource.of(Map.of("TestFraction", "1")))).getMessage();
        assertTrue(msg.startsWith("parameter TestFraction"), msg);
    }

    @Test
    void crossesRmiByValueAndPredictsTheSame() throws Exception {
        ApplicationSpace space = SyntheticBehaviour.generate(42, 80, true);
        NeuralNetworkEventCharacteriser c = new NeuralNetworkEventCharacteriser();
        c.characterise(space, labels(space), null);
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (ObjectOutputStream out = new ObjectOutputStream(bytes)) {
            out.writeObject(c);
        }
        try (ObjectInputStream in = new ObjectInputStream(new ByteArrayInputStream(bytes.toByteArray()))) {
            NeuralNetworkEventCharacteriser back = (NeuralNetworkEventCharacteriser) in.readObject();
            assertEquals(c, back);
            TrajectorySet s = space.getTrajectorySet("ts0003");
            assertEquals(c.predict(s), back.predict(s));
        }
    }
}
