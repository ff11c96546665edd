package macs.ofai.learning.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.List;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The public atomic write (issue 26): whole or not at all, the mode asked for, nothing left beside. */
class AtomicFileTest {
    @TempDir
    Path dir;

    private List<String> names() throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.map(p -> p.getFileName().toString()).sorted().toList();
        }
    }

    @Test
    void replacesWholeAndLeavesNothingBeside() throws IOException {
        Path f = dir.resolve("state.json");
        AtomicFile.writeString(f, "{\"a\": 1}");
        AtomicFile.writeString(f, "{\"a\": 2}");
        assertEquals("{\"a\": 2}", Files.readString(f));
        assertEquals(List.of("state.json"), names());
    }

    @Test
    void aFailingContentChangesNothing() throws IOException {
        Path f = dir.resolve("picture.png");
        AtomicFile.writeString(f, "old");
        IOException e = assertThrows(IOException.class, () -> AtomicFile.write(f, out -> {
            out.write("half".getBytes());
            throw new IOException("no PNG writer");
        }));
        assertTrue(e.getMessage().contains("no PNG writer"), e.getMessage());
        assertEquals("old", Files.readString(f));
        assertEquals(List.of("picture.png"), names());
    }

    @Test
    void theModeIsTheOneAskedForWhateverTheUmask() throws IOException {
        Path f = dir.resolve("issued.tsv");
        AtomicFile.writeString(f, "serial\thost\n", "rw-r-----");
        assertEquals("rw-r-----", PosixFilePermissions.toString(Files.getPosixFilePermissions(f)));
        AtomicFile.writeString(f, "serial\thost\n1\tlab\n", "rw-r--r--");
        assertEquals("rw-r--r--", PosixFilePermissions.toString(Files.getPosixFilePermissions(f)));
        assertEquals(List.of("issued.tsv"), names());
    }

    @Test
    void foldersMoveWholeOntoNothing() throws IOException {
        Path staging = Files.createDirectory(dir.resolve(".rec.partial-1"));
        Files.writeString(staging.resolve("recording.txt"), "seed 1");
        Path out = dir.resolve("rec");
        AtomicFile.move(staging, out);
        assertEquals("seed 1", Files.readString(out.resolve("recording.txt")));
        Path other = Files.createDirectory(dir.resolve(".other"));
        Files.writeString(other.resolve("x"), "x");
        assertThrows(StorageException.class, () -> AtomicFile.move(other, out), "moved onto a full folder");
        assertEquals("seed 1", Files.readString(out.resolve("recording.txt")));
    }
}
