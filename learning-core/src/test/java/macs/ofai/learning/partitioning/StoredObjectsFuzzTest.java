package macs.ofai.learning.partitioning;

import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;

import com.code_intelligence.jazzer.junit.FuzzTest;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.demo.DemoData;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.StoredObjectFormat;
import macs.ofai.learning.io.channelExtractor.ChannelExtractorStorage;
import macs.ofai.learning.io.eventCharacteriser.EventCharacteriserStorage;
import macs.ofai.learning.io.partitioner.PartitionerStorage;
import macs.ofai.learning.io.xml.XmlInput;

/**
 * Fuzzes the readers of stored learned objects (spec 2.3): any bytes read as a Partitioner,
 * ChannelExtractor or EventCharacteriser of the demo space either give an object or are refused
 * with a {@link StorageException} — never another exception. The inputs in
 * {@code StoredObjectsFuzzTestInputs/<method>} (the demo's own stored objects and findings kept as
 * regressions) are replayed in every test run; {@code bin/fuzz StoredObjectsFuzzTest#partitioner
 * 10m} fuzzes.
 */
class StoredObjectsFuzzTest {
    private static final ApplicationSpace SPACE = GraphPartitionerStorageTest.partitioned().getApplicationSpace(DemoData.SPACE);

    private static void readsOrRefuses(StoredObjectFormat<?, ?, ?> format, byte[] input) {
        try (XmlInput in = XmlInput.of(new ByteArrayInputStream(input), "fuzz.xml", null, null)) {
            assertNotNull(format.read(in, SPACE));
        } catch (StorageException e) {
            assertTrue(e.getMessage().startsWith("fuzz.xml"), e.getMessage());
        }
    }

    @FuzzTest(maxDuration = "10m")
    void partitioner(byte[] input) {
        readsOrRefuses(PartitionerStorage.FORMAT, input);
    }

    @FuzzTest(maxDuration = "10m")
    void channelExtractor(byte[] input) {
        readsOrRefuses(ChannelExtractorStorage.FORMAT, input);
    }

    @FuzzTest(maxDuration = "10m")
    void eventCharacteriser(byte[] input) {
        readsOrRefuses(EventCharacteriserStorage.FORMAT, input);
    }
}
