package macs.ofai.learning.channelExtraction;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import java.util.Set;

import org.junit.jupiter.api.Test;

import macs.ofai.learning.clustering.ClusteringThresholds;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.data.types.Index;
import macs.ofai.learning.demo.DemoData;
import macs.ofai.learning.partitioning.GraphPartitioner;

/** Relevant channels for outcome and cues (spec 5.5). */
class GraphChannelExtractorTest {

    @Test
    void outcomeChannelsOfTheDemoAreChannelAAndIndexChannel() {
        ApplicationSpace space = DemoData.actionA();
        GraphPartitioner p = new GraphPartitioner(Part.POST);
        p.partition(space);
        GraphChannelExtractor e = new GraphChannelExtractor(ChannelExtractor.Type.OUTCOME);
        e.extract(space, p);
        assertEquals(2, e.getNumberOfPartitions());
        assertEquals(Set.of("Channel A", "Index Channel"), e.getRelevantChannels(0));
        assertEquals(Set.of("Channel A", "Index Channel"), e.getRelevantChannels(1));
    }

    /**
     * 40 trials: the outcome (Index "Result") is predicted by the colour cue before the
     * application; "Noise" is different noise in every trial, "Light" varies but predicts nothing.
     */
    static ApplicationSpace cueSpace() {
        ApplicationSpace space = new ApplicationSpace("lift");
        Random r = new Random(3);
        for (int i = 0; i < 40; i++) {
            boolean heavy = i % 2 == 1;
            boolean bright = (i / 2) % 2 == 1;
            TrajectorySet s = new TrajectorySet(String.format("t%02d", i));
            GenericTrajectory<Index> result = new GenericTrajectory<>("Result", Index.class);
            GenericTrajectory<Index> colour = new GenericTrajectory<>("Colour", Index.class);
            GenericTrajectory<Double> noise = new GenericTrajectory<>("Noise", Double.class);
            GenericTrajectory<Double> light = new GenericTrajectory<>("Light", Double.class);
            for (int k = 0; k < 40; k++) {
                long t = 10L * k;
                boolean post = k >= 20;
                result.add(t, new Index(post ? (heavy ? 2 : 1) : 0));
                colour.add(t, new Index(post ? 0 : (heavy ? 5 : 6)));
                noise.addDouble(t, 5 + 3 * r.nextGaussian());
                light.addDouble(t, (bright ? 4.0 : 1.0) * (1 + 0.01 * r.nextGaussian()));
            }
            s.add(result);
            s.add(colour);
            s.add(noise);
            s.add(light);
            s.setBeginOfApplication(200);
            s.setEndOfApplication(300);
            space.addTrajectorySet(s);
        }
        return space;
    }

    @Test
    void predictiveCuesAreTheChannelsThatTellThePartitionsApartBeforeTheApplication() {
        ApplicationSpace space = cueSpace();
        GraphPartitioner p = new GraphPartitioner(Part.POST, ClusteringThresholds.defaults(), Set.of("Result"), 2, Set.of());
        p.partition(space);
        assertEquals(2, p.getNumberOfPartitions());
        GraphChannelExtractor cue = new GraphChannelExtractor(ChannelExtractor.Type.CUE);
        cue.extract(space, p);
        assertEquals(Set.of("Colour"), cue.getRelevantChannels(0));
        assertEquals(Set.of("Colour"), cue.getRelevantChannels(1));
    }

    @Test
    void withinPartitionFindsWhatVariesCoherentlyInsideAPartition() {
        ApplicationSpace space = cueSpace();
        GraphPartitioner p = new GraphPartitioner(Part.POST, ClusteringThresholds.defaults(), Set.of("Result"), 2, Set.of());
        p.partition(space);
        GraphChannelExtractor literal = new GraphChannelExtractor(ChannelExtractor.Type.CUE,
                GraphChannelExtractor.CueMethod.WITHIN_PARTITION, ClusteringThresholds.defaults(), 2);
        literal.extract(space, p);
        // Inside a partition Colour is one cluster and takes no part (rule 1), so the spec's
        // literal reading cannot find the cue that predicts the outcome. "Light" varies coherently
        // (bright/dark) and "Noise", every trial a cluster of its own, joins it: a union of
        // singletons equals any extension (DESIGN 6's closed form; the literal algorithm agrees).
        for (int i = 0; i < 2; i++) {
            assertEquals(Set.of("Light", "Noise"), literal.getRelevantChannels(i), literal.toString());
        }
    }
}
