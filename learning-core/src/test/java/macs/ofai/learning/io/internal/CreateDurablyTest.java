package macs.ofai.learning.io.internal;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CyclicBarrier;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.io.StorageException;

/**
 * {@link SpaceTransaction#createDurably}: threads that create the same missing folders at once all
 * succeed (one of them creates each folder, the others find it); a path whose part is a file, or a
 * link that leads nowhere, is refused with the path named.
 */
class CreateDurablyTest {
    @Test
    void threadsCreatingTheSameFoldersAtOnceAllSucceed(@TempDir Path dir) throws Exception {
        int threads = 8;
        ExecutorService pool = Executors.newFixedThreadPool(threads);
        try {
            for (int round = 0; round < 400; round++) {
                Path target = dir.resolve("r" + round).resolve("space").resolve("set");
                CyclicBarrier start = new CyclicBarrier(threads);
                List<Future<?>> done = new ArrayList<>();
                for (int t = 0; t < threads; t++) {
                    done.add(pool.submit(() -> {
                        start.await();
                        SpaceTransaction.createDurably(target);
                        return null;
                    }));
                }
                for (Future<?> f : done) {
                    f.get();
                }
                assertTrue(Files.isDirectory(target), target.toString());
            }
        } finally {
            pool.shutdownNow();
        }
    }

    @Test
    void aFileInThePathIsRefusedByName(@TempDir Path dir) throws Exception {
        Path file = Files.writeString(dir.resolve("space"), "not a folder");
        StorageException e = assertThrows(StorageException.class, () -> SpaceTransaction.createDurably(file.resolve("set")));
        assertTrue(e.getMessage().contains(file.toString()), e.getMessage());
        assertTrue(e.getMessage().contains("is not a folder"), e.getMessage());
        assertEquals("not a folder", Files.readString(file));
    }

    @Test
    void aLinkThatLeadsNowhereIsRefusedByName(@TempDir Path dir) throws Exception {
        Path link = Files.createSymbolicLink(dir.resolve("space"), dir.resolve("missing"));
        StorageException e = assertThrows(StorageException.class, () -> SpaceTransaction.createDurably(link));
        assertTrue(e.getMessage().contains("is not a folder"), e.getMessage());
        assertTrue(Files.notExists(dir.resolve("missing")));
    }

    @Test
    void aLinkToAFolderIsAccepted(@TempDir Path dir) throws Exception {
        Path real = Files.createDirectory(dir.resolve("real"));
        Path link = Files.createSymbolicLink(dir.resolve("space"), real);
        SpaceTransaction.createDurably(link);
        SpaceTransaction.createDurably(link.resolve("set"));
        assertTrue(Files.isDirectory(real.resolve("set")));
    }
}
