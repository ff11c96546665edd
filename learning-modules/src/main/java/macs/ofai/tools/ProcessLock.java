package macs.ofai.tools;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.Optional;

/**
 * An OS lock on a file, held for the life of this process (the kernel releases it when the
 * process dies, however it dies) and naming its holder: the file holds the holder's process ID.
 * What makes "one writer per store" and "one supervisor per deployment" true from the first
 * instant. The file itself stays (deleting a lock file races with the next taker).
 */
public final class ProcessLock implements AutoCloseable {
    private final Path file;
    private final FileChannel channel;
    private final FileLock lock;

    private ProcessLock(Path file, FileChannel channel, FileLock lock) {
        this.file = file;
        this.channel = channel;
        this.lock = lock;
    }

    /**
     * Takes the lock on {@code file} (created, with its folder, where missing) and writes this
     * process's ID into it; empty where another process (or another lock of this one) holds it.
     *
     * @throws IOException where the file cannot be created or opened
     */
    public static Optional<ProcessLock> tryTake(Path file) throws IOException {
        Path parent = file.toAbsolutePath().getParent();
        if (parent != null) {
            Files.createDirectories(parent);
        }
        FileChannel ch = FileChannel.open(file, StandardOpenOption.CREATE, StandardOpenOption.READ,
                StandardOpenOption.WRITE);
        FileLock l;
        try {
            l = ch.tryLock();
        } catch (OverlappingFileLockException e) {
            l = null;
        } catch (IOException e) {
            ch.close();
            throw e;
        }
        if (l == null) {
            ch.close();
            return Optional.empty();
        }
        ch.truncate(0);
        ch.write(ByteBuffer.wrap(Long.toString(ProcessHandle.current().pid()).getBytes(StandardCharsets.UTF_8)), 0);
        ch.force(true);
        return Optional.of(new ProcessLock(file, ch, l));
    }

    /** The process ID written into {@code file} by its holder, or "unknown". */
    public static String holder(Path file) {
        try {
            String who = Files.readString(file, StandardCharsets.UTF_8).strip();
            return who.isEmpty() ? "unknown" : who;
        } catch (IOException e) {
            return "unknown";
        }
    }

    /** The lock file. */
    public Path file() {
        return file;
    }

    /** Releases the lock (the file stays). */
    @Override
    public void close() {
        try {
            if (lock.isValid()) {
                lock.release();
            }
            channel.close();
        } catch (IOException e) {
            // closing the channel releases the lock in any case
        }
    }
}
