package macs.ofai.learning.modules;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.junit.jupiter.api.Test;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.channelExtraction.GraphChannelExtractor;
import macs.ofai.learning.comparison.ComparatorFactory;
import macs.ofai.learning.partitioning.GraphPartitioner;
import macs.ofai.tools.ParameterException;
import macs.ofai.tools.ParameterProvider;

/** The GraphPartitioner's and GraphChannelExtractor's options reach them from the config. */
class GraphAlgorithmOptionsTest {
    static final String GP = "macs.ofai.learning.partitioning.GraphPartitioner";
    static final String GCE = "macs.ofai.learning.channelExtraction.GraphChannelExtractor";

    static ApplicationSpacesModule demo() {
        Path demo = Path.of(System.getProperty("macs.root", "..")).resolve("demo/applicationSpacesModules/demo");
        return new ApplicationSpacesModule(ParameterProvider.of(Map.of("ModuleLocationReader", demo.toString(),
                "MediatypeReader", "filesystem", "ApplicationSpacesModuleReaderPackage", "DEFAULT"), "demo"));
    }

    static Map<String, String> partitioning(String... more) {
        Map<String, String> m = new HashMap<>(Map.of("Part", "POST", "Partitioner", GP));
        for (int i = 0; i < more.length; i += 2) {
            m.put(more[i], more[i + 1]);
        }
        return m;
    }

    @Test
    void partitionerOptions() throws Exception {
        try (ApplicationSpacesModule asm = demo()) {
            PartitioningModule plain = new PartitioningModule(ParameterProvider.of(partitioning(), "GraphPartitioner"));
            assertEquals(2, plain.partition(asm, "Action A").getNumberOfPartitions());

            PartitioningModule strict = new PartitioningModule(ParameterProvider.of(partitioning(
                    "MinimumSupport", "3", "ActionRelatedChannels", "Index Channel, Action A",
                    "Threshold:java.lang.Double-Correlation", "0.25",
                    "Threshold:java.lang.Double-Area:Channel A", "0.12"), "GraphPartitioner"));
            GraphPartitioner g = (GraphPartitioner) strict.partition(asm, "Action A");
            assertEquals(3, g.getMinimumSupport());
            assertEquals(Set.of("Index Channel", "Action A"), g.getActionRelatedChannels());
            var f = ComparatorFactory.getDefault();
            assertEquals(0.25, g.getThresholds().get("Channel B", f.forName("java.lang.Double-Correlation").orElseThrow()));
            assertEquals(0.12, g.getThresholds().get("Channel A", f.forName("java.lang.Double-Area").orElseThrow()));
            assertEquals(0.15, g.getThresholds().get("Channel B", f.forName("java.lang.Double-Area").orElseThrow()));
            assertEquals(0, g.getNumberOfPartitions(), "MinimumSupport 3 leaves no DSG of the demo");

            GraphPartitioner two = (GraphPartitioner) new PartitioningModule(ParameterProvider.of(partitioning(
                    "Threads", "2"), "GraphPartitioner")).partition(asm, "Action A");
            assertEquals(2, two.getThreads());
            assertEquals(2, two.getNumberOfPartitions(), "the same DSGs on two threads");

            GraphPartitioner onlyB = (GraphPartitioner) new PartitioningModule(ParameterProvider.of(partitioning(
                    "ActionRelatedChannels", "Channel B"), "GraphPartitioner")).partition(asm, "Action A");
            assertEquals(0, onlyB.getNumberOfPartitions());
        }
    }

    @Test
    void badOptionsNameTheParameter() {
        for (List<String> bad : List.of(
                List.of("Threshold:no.such.Comparator", "0.2", "no comparator named 'no.such.Comparator'"),
                List.of("Threshold:java.lang.Double-Area", "1.5", "outside [0, 1]"),
                List.of("Threshold:java.lang.Double-Area", "wide", "Threshold:java.lang.Double-Area"),
                List.of("Threshold:java.lang.Double-Area:", "0.2", "no channel"),
                List.of("MinimumSupport", "0", "MinimumSupport"),
                List.of("Threads", "0", "outside 1..1024"),
                List.of("Thresholds", "0.2", "unknown parameter"))) {
            ParameterException e = assertThrows(ParameterException.class, () -> new PartitioningModule(
                    ParameterProvider.of(partitioning(bad.get(0), bad.get(1)), "GraphPartitioner")), bad.toString());
            assertTrue(e.getMessage().contains(bad.get(0)) && e.getMessage().contains(bad.get(2)), e.getMessage());
        }
    }

    @Test
    void channelExtractorOptions() throws Exception {
        Map<String, String> m = new HashMap<>(Map.of("Type", "CUE", "ChannelExtractor", GCE, "CueMethod", "WITHIN_PARTITION",
                "MinimumSupport", "2", "Threshold:macs.ofai.learning.data.types.Index", "0.2"));
        try (ApplicationSpacesModule asm = demo()) {
            new PartitioningModule(ParameterProvider.of(partitioning(), "GraphPartitioner")).partition(asm, "Action A");
            GraphChannelExtractor e = (GraphChannelExtractor) new RelevantSensorChannelExtractionModule(
                    ParameterProvider.of(m, "Cue")).extractRelevantSensorChannels(asm, "Action A", (String) null);
            assertEquals(ChannelExtractor.Type.CUE, e.getType());
            assertEquals(GraphChannelExtractor.CueMethod.WITHIN_PARTITION, e.getCueMethod());
            assertEquals(2, e.getNumberOfPartitions());
        }
        m.put("CueMethod", "SOMETIMES");
        ParameterException e = assertThrows(ParameterException.class,
                () -> new RelevantSensorChannelExtractionModule(ParameterProvider.of(m, "Cue")));
        assertTrue(e.getMessage().contains("CueMethod"), e.getMessage());
    }
}
