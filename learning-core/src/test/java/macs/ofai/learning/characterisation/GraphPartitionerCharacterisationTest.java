package macs.ofai.learning.characterisation;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Map;
import java.util.Set;

import org.junit.jupiter.api.Test;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.channelExtraction.GraphChannelExtractor;
import macs.ofai.learning.clustering.ClusteringThresholds;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.partitioning.GraphPartitioner;

/**
 * Both characterisers behind the real GraphPartitioner and GraphChannelExtractor (spec 5) on
 * {@link SyntheticBehaviour}. The noise channels form partitions of their own on noisy data, so the
 * partitioner keeps only DSGs with a node of the label channel ({@code ActionRelatedChannels},
 * DESIGN 6 rule 6): the two outcomes.
 */
class GraphPartitionerCharacterisationTest {

    @Test
    void characterisesTheGraphPartitionersPartitions() {
        ApplicationSpace space = SyntheticBehaviour.generate(42, 120, true);
        GraphPartitioner partitioner = new GraphPartitioner(Part.POST, ClusteringThresholds.defaults(),
                Set.of(SyntheticBehaviour.LABEL), GraphPartitioner.DEFAULT_MINIMUM_SUPPORT, Set.of());
        partitioner.partition(space);
        space.addPartitioner("PartitioningModule", partitioner);
        assertEquals(2, partitioner.getNumberOfPartitions());
        // the same partitions as the known labels, whichever number each got
        LabelPartitioner known = new LabelPartitioner(SyntheticBehaviour.LABEL, 2, Map.of());
        known.partition(space);
        int first = partitioner.getMembers(0).equals(known.getMembers(0)) ? 0 : 1;
        assertEquals(known.getMembers(0), partitioner.getMembers(first));
        assertEquals(known.getMembers(1), partitioner.getMembers(1 - first));

        GraphChannelExtractor outcome = new GraphChannelExtractor(ChannelExtractor.Type.OUTCOME);
        outcome.extract(space, partitioner);
        space.addChannelExtractor("RelevantSensorChannelExtractionModule", outcome);
        assertTrue(outcome.getRelevantChannels(first).contains(SyntheticBehaviour.OUTCOME),
                outcome.getRelevantChannels(first).toString());

        PrototypeEventCharacteriser prototypes = new PrototypeEventCharacteriser();
        prototypes.characterise(space, partitioner, outcome);
        // outcome 0 ramps down to -(390 - 200) / 50 = -3.8, outcome 1 up to +3.8 (noise 0.3 per sample)
        double[] down = ((NumericPrototype) prototypes.prototype(first, SyntheticBehaviour.OUTCOME, Part.POST)
                .orElseThrow()).values();
        double[] up = ((NumericPrototype) prototypes.prototype(1 - first, SyntheticBehaviour.OUTCOME, Part.POST)
                .orElseThrow()).values();
        assertEquals(-3.8, down[down.length - 1], 0.3);
        assertEquals(3.8, up[up.length - 1], 0.3);
        // exactly what the known labels give for the same members
        PrototypeEventCharacteriser byLabel = new PrototypeEventCharacteriser();
        byLabel.characterise(space, known, new FixedChannelExtractor(ChannelExtractor.Type.OUTCOME, 2,
                Map.of(0, Set.of(SyntheticBehaviour.OUTCOME), 1, Set.of(SyntheticBehaviour.OUTCOME))));
        assertArrayEquals(((NumericPrototype) byLabel.prototype(0, SyntheticBehaviour.OUTCOME, Part.POST)
                .orElseThrow()).values(), down);
        Provenance prov = prototypes.getProvenance();
        assertEquals("PartitioningModule", prov.partitionerName());
        assertEquals(GraphPartitioner.class.getName(), prov.partitionerClass());
        assertEquals("RelevantSensorChannelExtractionModule", prov.channelExtractorName());
        assertEquals(120, prov.numberOfSets());

        GraphChannelExtractor cue = new GraphChannelExtractor(ChannelExtractor.Type.CUE);
        cue.extract(space, partitioner);
        NeuralNetworkEventCharacteriser network = new NeuralNetworkEventCharacteriser();
        network.characterise(space, partitioner, cue);
        double accuracy = network.getTestAccuracy().orElseThrow();
        assertTrue(accuracy >= 0.9, "held-out accuracy " + accuracy + " with inputs " + network.getInputChannels()
                + ", cue channels " + cue.getRelevantChannels(0) + cue.getRelevantChannels(1));
    }
}
