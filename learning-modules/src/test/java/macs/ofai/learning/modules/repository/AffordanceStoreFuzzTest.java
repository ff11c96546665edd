package macs.ofai.learning.modules.repository;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.zip.CRC32C;

import com.code_intelligence.jazzer.junit.FuzzTest;

/**
 * Fuzzes the reader of the old affordance store (imported into the repository's database): the input, framed as one record with a valid length and
 * CRC-32C (so that it reaches deserialisation), is read as the store's log, and as it stands as
 * the store's snapshot; opening either gives a store or an {@link IOException}, never another
 * exception, and never a hang (the deserialisation filter bounds depth and claims). In a normal test
 * run the inputs in {@code AffordanceStoreFuzzTestInputs/opensOrRefuses} are replayed;
 * {@code bin/fuzz AffordanceStoreFuzzTest#opensOrRefuses 10m} fuzzes.
 */
class AffordanceStoreFuzzTest {
    private static final byte[] MAGIC = "MACSARR1".getBytes(StandardCharsets.US_ASCII);

    @FuzzTest(maxDuration = "10m")
    void opensOrRefuses(byte[] input) throws IOException {
        Path dir = Files.createTempDirectory("store-fuzz");
        try {
            CRC32C crc = new CRC32C();
            crc.update(input);
            ByteBuffer framed = ByteBuffer.allocate(MAGIC.length + 8 + input.length);
            framed.put(MAGIC).putInt(input.length).putInt((int) crc.getValue()).put(input);
            Files.write(dir.resolve(AffordanceStore.LOG), framed.array());
            open(dir);
            Files.delete(dir.resolve(AffordanceStore.LOG));
            Files.write(dir.resolve(AffordanceStore.SNAPSHOT), input);
            open(dir);
        } finally {
            try (var s = Files.walk(dir)) {
                for (Path p : s.sorted(Comparator.reverseOrder()).toList()) {
                    Files.delete(p);
                }
            }
        }
    }

    private static void open(Path dir) {
        try {
            AffordanceStore.read(dir).entries().values().forEach(BehaviourAffordances::behaviour);
        } catch (IOException e) {
            // the documented failure: unreadable or corrupt
        }
    }
}
