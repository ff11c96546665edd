package macs.ofai.system;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;

/**
 * One atomic write (issue 26): no code outside the storage's own {@code io/internal} renames files
 * into place itself ({@code ATOMIC_MOVE}); everything else (the supervisor's state file, the README
 * tables, the certificates, the world picture, the recordings) uses {@code macs.ofai.learning.io.AtomicFile}.
 */
class OneAtomicWriteTest {

    @Test
    void onlyTheStorageRenamesFilesIntoPlace() throws IOException {
        List<String> copies = new ArrayList<>();
        try (Stream<Path> files = Files.walk(Repository.root())) {
            for (Path f : files.filter(p -> p.toString().endsWith(".java") && p.toString().contains("/src/main/")
                    && !p.toString().contains("/io/internal/") && !p.toString().contains("/target/")).toList()) {
                List<String> lines = Files.readAllLines(f);
                for (int i = 0; i < lines.size(); i++) {
                    if (lines.get(i).contains("ATOMIC_MOVE")) {
                        copies.add(Repository.root().relativize(f) + ":" + (i + 1) + ": " + lines.get(i).strip());
                    }
                }
            }
        }
        assertEquals(List.of(), copies, "atomic renames written again outside io/internal (use AtomicFile)");
    }
}
