package macs.ofai.learning.io.partitioner;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.MediaType;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.TestPartitioner;
import macs.ofai.learning.io.TestPartitionerReader;
import macs.ofai.learning.io.TestPartitionerWriter;

/** The Partitioner factories choose by class (writer) and by the root's class attribute (reader). */
class PartitionerStorageTest {

    private static ApplicationSpace space() {
        ApplicationSpace s = new ApplicationSpace("Action A");
        s.addTrajectorySet(new TrajectorySet("ts00"));
        s.addTrajectorySet(new TrajectorySet("ts01"));
        return s;
    }

    @Test
    void roundTripThroughTheFactories(@TempDir Path dir) throws Exception {
        TestPartitioner p = new TestPartitioner(Part.POST, "a <note> & \"more\"", List.of(Set.of("ts00"), Set.of("ts01")));
        assertInstanceOf(TestPartitionerWriter.class, PartitionerWriterFactory.getWriter(p, MediaType.FILESYSTEM));
        assertInstanceOf(TestPartitionerReader.class,
                PartitionerReaderFactory.getReader(TestPartitioner.class.getName(), MediaType.FILESYSTEM));
        Path file = dir.resolve("p.xml");
        PartitionerWriterFactory.write(p, file);
        String xml = Files.readString(file);
        assertTrue(xml.startsWith("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Partitioner class=\""
                + TestPartitioner.class.getName() + "\" part=\"POST\">"), xml);
        assertEquals(p, PartitionerReaderFactory.read(file, space()));
    }

    @Test
    void unknownClassesAreRefusedByName(@TempDir Path dir) throws Exception {
        StorageException e = assertThrows(StorageException.class,
                () -> PartitionerReaderFactory.getReader("java.lang.ProcessBuilder", MediaType.FILESYSTEM));
        assertTrue(e.getMessage().contains("java.lang.ProcessBuilder") && e.getMessage().contains("known:"), e.getMessage());
        Path file = dir.resolve("p.xml");
        Files.writeString(file, "<?xml version=\"1.0\"?>\n<Partitioner>\n</Partitioner>\n");
        e = assertThrows(StorageException.class, () -> PartitionerReaderFactory.read(file, space()));
        assertTrue(e.getMessage().contains("lacks attribute 'class'"), e.getMessage());
        Files.writeString(file, "<?xml version=\"1.0\"?>\n<ChannelExtractor class=\"x\"/>\n");
        e = assertThrows(StorageException.class, () -> PartitionerReaderFactory.read(file, space()));
        assertTrue(e.getMessage().contains("expected <Partitioner>"), e.getMessage());
    }
}
