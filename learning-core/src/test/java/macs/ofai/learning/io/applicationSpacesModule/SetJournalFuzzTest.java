package macs.ofai.learning.io.applicationSpacesModule;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.zip.CRC32C;

import org.junit.jupiter.api.Test;

import com.code_intelligence.jazzer.junit.FuzzTest;

import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.io.IoTestData;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.internal.FolderNames;
import macs.ofai.learning.io.internal.SetJournal;

/**
 * Fuzzes the journal reader with hostile journals: any bytes as a module folder's journal either
 * read — every set named by folder names that decode to IDs, so that nothing read or replayed can
 * point outside the module folder — or are refused with a {@link StorageException} naming the
 * journal; never another exception, and the module reader over the same folder likewise. The
 * inputs in {@code SetJournalFuzzTestInputs/readsOrRefuses} (journals of both formats, a record of
 * another generation, a record cut short, a record naming {@code ..}) are replayed in every test
 * run. Where the input's last byte is odd, each record's checksum is first made to match, so that
 * the fuzzer reaches the payload's decoding; {@code bin/fuzz SetJournalFuzzTest#readsOrRefuses 10m} fuzzes.
 */
class SetJournalFuzzTest {
    private static final String JOURNAL = ".journal-0000000000000000";

    /** The journal {@code input} in a new module folder: what the journal reader and the module reader make of it. */
    private static Map<String, Map<String, SetJournal.Entry>> readBoth(byte[] input, Path folder) throws IOException {
        Files.createDirectories(folder);
        Files.write(folder.resolve(JOURNAL), input);
        Map<String, Map<String, SetJournal.Entry>> read = SetJournal.read(folder);
        ApplicationSpacesModule module = new ApplicationSpacesModuleFileReader().read(folder);
        return read.isEmpty() || module != null ? read : null;
    }

    /**
     * {@code input} with the checksum of each record (as far as they follow one another) made to
     * match: so that the fuzzer, which cannot compute checksums, reaches the payload's decoding.
     */
    static byte[] sealed(byte[] input) {
        byte[] out = input.clone();
        ByteBuffer b = ByteBuffer.wrap(out);
        for (int at = 0; at + 12 <= out.length; ) {
            int magic = b.getInt(at);
            // MJR2 and MJRV (a revoked record) carry the generation; MJR1 does not
            int extra = magic == 0x4D4A5232 || magic == 0x4D4A5256 ? 8 : magic == 0x4D4A5231 ? 0 : -1;
            int length = b.getInt(at + 4);
            if (extra < 0 || length < 0 || length > out.length - at - 12 - extra) {
                break;
            }
            CRC32C c = new CRC32C();
            c.update(out, at + 12, extra + length);
            b.putInt(at + 8, (int) c.getValue());
            at += 12 + extra + length;
        }
        return out;
    }

    @FuzzTest(maxDuration = "10m")
    void readsOrRefuses(byte[] input) throws IOException {
        Path folder = Files.createTempDirectory("journal-fuzz").resolve("module");
        try {
            // an odd last byte: the records' checksums made to match first
            boolean seal = input.length > 0 && (input[input.length - 1] & 1) == 1;
            Map<String, Map<String, SetJournal.Entry>> read = readBoth(seal ? sealed(input) : input, folder);
            read.forEach((space, sets) -> {
                FolderNames.decode(space);
                sets.forEach((set, entry) -> entry.files().forEach(f -> FolderNames.decode(f.folder())));
            });
        } catch (StorageException e) {
            assertTrue(e.getMessage().startsWith(folder.toString()), e.getMessage());
        } finally {
            IoTestData.deleteTree(folder.getParent());
        }
    }

    private static byte[] seed(String name) throws IOException {
        try (InputStream in = SetJournalFuzzTest.class.getResourceAsStream("SetJournalFuzzTestInputs/readsOrRefuses/" + name)) {
            return in.readAllBytes();
        }
    }

    /** The seeds say what they should: so the fuzzer starts from journals that read, and from one refused. */
    @Test
    void theSeedsReadAsTheirNamesSay(@org.junit.jupiter.api.io.TempDir Path dir) throws IOException {
        assertEquals(2, readBoth(seed("two-records"), dir.resolve("a")).get("space").size());
        assertEquals(1, readBoth(seed("first-format"), dir.resolve("b")).get("space").size());
        assertEquals(1, readBoth(seed("other-generation"), dir.resolve("c")).get("space").size(),
                "the record of another generation ends the journal");
        assertEquals(1, readBoth(seed("cut-short"), dir.resolve("d")).get("space").size());
        StorageException e = assertThrows(StorageException.class, () -> readBoth(seed("parent-folder"), dir.resolve("e")));
        assertTrue(e.getMessage().contains(JOURNAL), e.getMessage());
    }
}
