package macs.ofai.learning.partitioning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.channelExtraction.GraphChannelExtractor;
import macs.ofai.learning.clustering.ClusteringThresholds;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.demo.DemoData;
import macs.ofai.learning.io.MediaType;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleReaderFactory;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleWriterFactory;

/** GraphPartitioner and GraphChannelExtractor written with their space and read back equal. */
class GraphPartitionerStorageTest {

    static ApplicationSpacesModule partitioned() {
        ApplicationSpacesModule m = DemoData.module();
        ApplicationSpace space = m.getApplicationSpace(DemoData.SPACE);
        ClusteringThresholds t = ClusteringThresholds.defaults().forComparator("java.lang.Double-Correlation", 0.25)
                .forChannel("Channel A", "java.lang.Double-Area", 0.12);
        GraphPartitioner p = new GraphPartitioner(Part.POST, t, Set.of("Index Channel", "Action A"), 2, Set.of());
        p.partition(space);
        space.addPartitioner("GraphPartitioner", p);
        GraphChannelExtractor outcome = new GraphChannelExtractor(ChannelExtractor.Type.OUTCOME);
        outcome.extract(space, p);
        space.addChannelExtractor("Outcome", outcome);
        GraphChannelExtractor cue = new GraphChannelExtractor(ChannelExtractor.Type.CUE,
                GraphChannelExtractor.CueMethod.WITHIN_PARTITION, t, 2);
        cue.extract(space, p);
        space.addChannelExtractor("Cue", cue);
        return m;
    }

    static Path write(ApplicationSpacesModule m, Path dir) throws Exception {
        Path loc = dir.resolve("m");
        ApplicationSpacesModuleWriterFactory.getWriter(MediaType.FILESYSTEM).write(m, loc.toString());
        return loc;
    }

    static ApplicationSpacesModule read(Path loc) throws Exception {
        return ApplicationSpacesModuleReaderFactory.getReader(MediaType.FILESYSTEM).read(loc.toString());
    }

    @Test
    void roundTripWithEveryOption(@TempDir Path dir) throws Exception {
        ApplicationSpacesModule m = partitioned();
        ApplicationSpacesModule back = read(write(m, dir));
        assertEquals(m, back);
        ApplicationSpace space = back.getApplicationSpace(DemoData.SPACE);
        GraphPartitioner p = (GraphPartitioner) space.getPartitioner("GraphPartitioner");
        assertEquals(Set.of("Action A", "Index Channel"), p.getActionRelatedChannels());
        assertEquals(0.12, p.getThresholds().get("Channel A",
                macs.ofai.learning.comparison.ComparatorFactory.getDefault().forName("java.lang.Double-Area").orElseThrow()));
        assertEquals(DemoData.SPACE, p.getProvenance().applicationSpaceID());
        // the restored partitioner answers queries like the original
        GraphPartitioner original = (GraphPartitioner) m.getApplicationSpace(DemoData.SPACE).getPartitioner("GraphPartitioner");
        space.getTrajectorySets().forEach(s -> assertEquals(original.query(s), p.query(s)));
        assertEquals(original.getDependencyGraph().finalEdges().size(), p.getDependencyGraph().finalEdges().size());
    }

    static Path partitionerFile(Path loc) throws Exception {
        try (Stream<Path> s = Files.walk(loc)) {
            return s.filter(f -> f.toString().endsWith(".xml") && f.getParent().getFileName().toString().equals("partitioners"))
                    .findFirst().orElseThrow();
        }
    }

    @Test
    void brokenStoredPartitionersAreClearErrorsWithFileAndLine(@TempDir Path dir) throws Exception {
        Path loc = write(partitioned(), dir);
        Path f = partitionerFile(loc);
        String good = Files.readString(f);
        List<String[]> cases = List.of(
                new String[] {"<Set>ts03</Set>", "<Set>ts09</Set>", "not in ApplicationSpace"},
                new String[] {"comparator=\"java.lang.Double-Area\"", "comparator=\"no.such.Comparator\"", "no comparator named"},
                new String[] {"<Part>POST</Part>", "<Part>LATER</Part>", "LATER"},
                new String[] {"<MinimumSupport>2</MinimumSupport>", "<MinimumSupport>0</MinimumSupport>", "MinimumSupport"});
        for (String[] c : cases) {
            assertTrue(good.contains(c[0]), c[0]);
            Files.writeString(f, good.replace(c[0], c[1]));
            StorageException e = assertThrows(StorageException.class, () -> read(loc), c[1]);
            assertTrue(e.getMessage().contains(c[2]) && e.getMessage().contains(f.getFileName().toString()),
                    e.getMessage());
            assertTrue(e.getLine() > 0, e.getMessage());
        }
        Files.writeString(f, good);
        assertEquals(partitioned(), read(loc));
    }
}
