package macs.ofai.learning.characterisation;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Set;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.channelExtraction.GraphChannelExtractor;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.io.MediaType;
import macs.ofai.learning.io.applicationSpace.ApplicationSpaceReaderFactory;
import macs.ofai.learning.io.applicationSpace.ApplicationSpaceWriterFactory;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleReaderFactory;
import macs.ofai.learning.partitioning.GraphPartitioner;

/**
 * The repository's demo ApplicationSpace "Action A" (DESIGN 8) partitioned by the GraphPartitioner,
 * its relevant channels extracted and characterised, then stored and read back with the space
 * (spec 2.3: {@code <space>/eventCharacterisers/<name>.xml}).
 */
class DemoCharacterisationTest {
    @TempDir
    Path tmp;

    static ApplicationSpace demo() throws Exception {
        Path root = Path.of(System.getProperty("macs.root", ".."));
        Path module = root.resolve("demo/applicationSpacesModules/demo");
        assertTrue(Files.isDirectory(module), "no demo at " + module.toAbsolutePath());
        return ApplicationSpacesModuleReaderFactory.getReader(MediaType.FILESYSTEM)
                .readApplicationSpace("Action A", module.toString());
    }

    @Test
    void prototypesOfTheDemoAreStoredWithTheSpace() throws Exception {
        ApplicationSpace space = demo();
        GraphPartitioner partitioner = new GraphPartitioner(Part.POST);
        partitioner.partition(space);
        space.addPartitioner("PartitioningModule", partitioner);
        GraphChannelExtractor outcome = new GraphChannelExtractor(ChannelExtractor.Type.OUTCOME);
        outcome.extract(space, partitioner);
        space.addChannelExtractor("RelevantSensorChannelExtractionModule", outcome);
        assertEquals(2, partitioner.getNumberOfPartitions());
        int p = partitioner.getMembers(0).contains("ts00") ? 0 : 1;
        assertEquals(Set.of("ts00", "ts01"), partitioner.getMembers(p));

        PrototypeEventCharacteriser prototypes = new PrototypeEventCharacteriser(5);
        prototypes.characterise(space, partitioner, outcome);
        assertEquals(Set.of("Channel A", "Index Channel"), prototypes.getCharacterisedChannels());
        // Channel A before the application (stamps 0, 100, ..., 400, begin 500), from the demo files:
        // ts00 0.3 0.3004 0.3006 0.3005 0.3002, ts01 0.2003 0.2004 0.2003 0.2 0.1997; the five points
        // fall on the stamps, so the prototype is their mean and half their difference
        NumericPrototype cue = (NumericPrototype) prototypes.prototype(p, "Channel A", Part.PRE).orElseThrow();
        assertArrayEquals(new double[] {0.25015, 0.2504, 0.25045, 0.25025, 0.24995}, cue.values(), 1e-12);
        assertArrayEquals(new double[] {0.04985, 0.05, 0.05015, 0.05025, 0.05025}, cue.spreads(), 1e-12);
        assertEquals(2, cue.n());
        assertTrue(prototypes.prototype(p, "Index Channel", Part.POST).orElseThrow() instanceof CategoricalPrototype c
                && c.n() == 2);

        space.addEventCharacteriser("EventCharacteriserModule", prototypes);
        Path folder = tmp.resolve("Action A");
        ApplicationSpaceWriterFactory.getWriter(MediaType.FILESYSTEM).write(space, folder.toString());
        assertTrue(Files.isRegularFile(folder.resolve("eventCharacterisers").resolve("EventCharacteriserModule.xml")));
        ApplicationSpace back = ApplicationSpaceReaderFactory.getReader(MediaType.FILESYSTEM).read(folder.toString());
        assertEquals(prototypes, back.getEventCharacteriser("EventCharacteriserModule"));
    }
}
