package macs.ofai.learning.io.internal;

import macs.ofai.learning.io.StorageException;
import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.channels.Channels;
import java.nio.channels.FileChannel;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.DirectoryStream;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.nio.file.attribute.BasicFileAttributes;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ThreadLocalRandom;

/**
 * Replacing files so that a crash leaves the old or the new content, never half of one
 * (DESIGN.md section 3): the new content goes into a temporary file in the same folder (a name
 * starting with a dot, which no encoded ID has), is flushed and forced to the device, and is then
 * renamed over the target in one atomic step; the folder is forced too, so that the rename itself
 * survives a crash.
 */
public final class AtomicFiles {
    /** The size of the output buffer of {@link #write}. */
    static final int BUFFER = 1 << 16;

    private AtomicFiles() {
    }

    /** Writes content to a stream; may throw I/O errors. */
    @FunctionalInterface
    public interface Content {
        void writeTo(OutputStream out) throws IOException;
    }

    /**
     * Replaces {@code target} atomically by what {@code content} writes. On any failure the
     * temporary file is removed and {@code target} is as it was.
     *
     * @throws IOException what {@code content} or the file system threw; a {@link StorageException}
     *                     naming the target where the file system failed
     */
    public static void write(Path target, Content content) throws IOException {
        Path tmp = writeTemporary(target, content, true);
        commit(tmp, target, true);
    }

    /**
     * Replaces each of several files atomically, as {@link #write} does one, with their forces
     * shared: every new content goes into its temporary file, all of them are forced at once
     * ({@link Forces#forceAll}: up to {@link ParallelIO#forceThreads()} in parallel, so that they
     * share the device's cache flushes), then each is renamed over its target in the order given
     * and each folder is forced once. One after another, each file would wait for two flushes of
     * its own — and behind whatever else the file system is writing back at the time.
     *
     * <p>On a failure before the renames, every temporary file is removed and every target is as
     * it was. A rename that fails leaves that target and the ones after it as they were, the ones
     * before it replaced (each target holds its old content or its new one whole, never part of
     * one); their folders are still forced before the error is thrown.
     *
     * @param contents each target and what its new content is
     * @throws IOException what a content or the file system threw; a {@link StorageException}
     *                     naming the target where the file system failed
     */
    public static void writeAll(Map<Path, Content> contents) throws IOException {
        record Staged(Path tmp, Path target) {
        }
        List<Staged> staged = new ArrayList<>(contents.size());
        Forces forces = new Forces();
        try {
            for (Map.Entry<Path, Content> e : contents.entrySet()) {
                Path tmp = writeTemporary(e.getKey(), e.getValue(), false);
                staged.add(new Staged(tmp, e.getKey()));
                forces.file(tmp);
            }
            forces.forceAll();
        } catch (IOException | RuntimeException e) {
            staged.forEach(s -> deleteQuietly(s.tmp()));
            throw e;
        }
        Set<Path> folders = new LinkedHashSet<>();
        IOException failure = null;
        for (Staged s : staged) {
            if (failure != null) {
                deleteQuietly(s.tmp());
                continue;
            }
            try {
                commit(s.tmp(), s.target(), false);
                folders.add(s.target().toAbsolutePath().getParent());
            } catch (IOException e) {
                failure = e;
            }
        }
        for (Path folder : folders) {
            try {
                forceFolder(folder);
            } catch (IOException e) {
                if (failure == null) {
                    failure = e;
                } else {
                    failure.addSuppressed(e);
                }
            }
        }
        if (failure != null) {
            throw failure;
        }
    }

    /**
     * Writes what {@code content} writes into a new temporary file next to {@code target} (the
     * first step of {@link #write}) and returns its path; {@link #commit} then renames it into
     * place. On failure nothing is left behind.
     *
     * @param force whether to force the content to the device before returning
     */
    public static Path writeTemporary(Path target, Content content, boolean force) throws IOException {
        Path dir = target.toAbsolutePath().getParent();
        Path tmp = temporarySibling(target, "tmp");
        boolean done = false;
        try {
            writeNew(tmp, target, content, force);
            done = true;
        } catch (NoSuchFileException e) {
            throw new StorageException(dir, "folder does not exist", e);
        } finally {
            if (!done) {
                deleteQuietly(tmp);
            }
        }
        return tmp;
    }

    /**
     * Writes what {@code content} writes into the new file {@code file} (which must not exist),
     * forcing it to the device where {@code force}; errors name {@code shown}, the file's final
     * place. On failure a partial {@code file} may remain: the caller removes it.
     *
     * @throws StorageException naming {@code shown} where the file system fails (a full disk, a
     *                          missing folder, a file in the way); what {@code content} throws
     *                          as a StorageException passes unchanged
     */
    public static void writeNew(Path file, Path shown, Content content, boolean force) throws IOException {
        try (FileChannel ch = FileChannel.open(file, StandardOpenOption.CREATE_NEW, StandardOpenOption.WRITE)) {
            OutputStream out = new BufferedOutputStream(Channels.newOutputStream(ch), BUFFER);
            content.writeTo(out);
            out.flush();
            if (force) {
                ch.force(true);
            }
        } catch (StorageException e) {
            throw e;
        } catch (IOException e) {
            throw writeFailure(file, shown, e);
        }
    }

    /** The StorageException naming {@code shown} for a failure {@code e} to write the new {@code file}. */
    private static StorageException writeFailure(Path file, Path shown, IOException e) {
        if (e instanceof FileAlreadyExistsException) {
            return new StorageException(shown, "cannot write: " + file + " already exists", e);
        }
        if (e instanceof NoSuchFileException) {
            return new StorageException(shown, "cannot write: the folder " + file.toAbsolutePath().getParent()
                    + " does not exist", e);
        }
        return new StorageException(shown, "cannot write: " + describe(e), e);
    }

    /**
     * Writes {@code bytes} into the new file {@code file} (which must not exist), unbuffered and
     * not forced; errors name {@code shown}, the file's final place.
     *
     * @throws StorageException naming {@code shown} where the file system fails
     */
    public static void writeNew(Path file, Path shown, byte[] bytes) throws StorageException {
        try (FileChannel ch = FileChannel.open(file, StandardOpenOption.CREATE_NEW, StandardOpenOption.WRITE)) {
            java.nio.ByteBuffer b = java.nio.ByteBuffer.wrap(bytes);
            while (b.hasRemaining()) {
                ch.write(b);
            }
        } catch (IOException e) {
            throw writeFailure(file, shown, e);
        }
    }

    /** An I/O error's own message, or its class where it has none ("No space left on device"). */
    public static String describe(IOException e) {
        String m = e.getMessage();
        if (e instanceof java.nio.file.FileSystemException f && f.getReason() != null) {
            m = f.getReason();
        }
        return m == null || m.isBlank() ? e.getClass().getSimpleName() : m;
    }

    /** Removes {@code p} (a file or a tree) where it can; a leftover is a hidden name the next writer removes. */
    public static void deleteQuietly(Path p) {
        try {
            deleteTree(p);
        } catch (IOException ignored) {
            // hidden, and removed by the next writer's recovery
        }
    }

    /**
     * Forces a file's content to the device.
     *
     * @throws StorageException naming the file where it cannot be opened or forced
     */
    public static void forceFile(Path file) throws StorageException {
        try (FileChannel ch = FileChannel.open(file, StandardOpenOption.WRITE)) {
            ch.force(true);
        } catch (NoSuchFileException e) {
            throw new StorageException(file, "file does not exist", e);
        } catch (IOException e) {
            throw new StorageException(file, "cannot force the file to the device: " + describe(e), e);
        }
    }

    /**
     * Renames {@code tmp} over {@code target} atomically and, where {@code force}, forces the
     * folder so that the rename is durable.
     */
    public static void commit(Path tmp, Path target, boolean force) throws IOException {
        try {
            Files.move(tmp, target, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
        } catch (AtomicMoveNotSupportedException e) {
            deleteQuietly(tmp);
            throw new StorageException(target, "the file system cannot replace files atomically", e);
        } catch (IOException e) {
            deleteQuietly(tmp);
            throw new StorageException(target, "cannot replace: " + describe(e), e);
        }
        if (force) {
            forceFolder(target.toAbsolutePath().getParent());
        }
    }

    /**
     * Renames the folder (or file) {@code from} to {@code to} atomically; {@code to} must not
     * exist (or be an empty folder).
     */
    public static void moveAtomically(Path from, Path to) throws IOException {
        try {
            Files.move(from, to, StandardCopyOption.ATOMIC_MOVE);
        } catch (FileAlreadyExistsException e) {
            throw new StorageException(to, "already exists", e);
        } catch (IOException e) {
            throw new StorageException(to, "cannot rename " + from + " to it: " + describe(e), e);
        }
    }

    /**
     * Renames the folder {@code from} to {@code to}, where a folder (or anything) may already be:
     * that is first renamed aside to a hidden sibling, returned for the caller to delete once the
     * new one is durable in place (null where nothing was there). The rename is tried first and
     * the place looked at only where it fails, so that storing a new folder costs one rename and
     * no exception. Where {@code from} cannot be renamed in after all, what was there is renamed
     * back before the error is thrown.
     *
     * @throws StorageException naming the folder that could not be renamed
     */
    public static Path moveInto(Path from, Path to) throws IOException {
        try {
            moveAtomically(from, to);
            return null;
        } catch (StorageException e) {
            // a non-empty folder (or a file, or a link) is in the way: renamed aside below
            if (!Files.exists(to, java.nio.file.LinkOption.NOFOLLOW_LINKS)) {
                throw e;
            }
        }
        Path aside = temporarySibling(to, "old");
        moveAtomically(to, aside);
        try {
            moveAtomically(from, to);
        } catch (IOException e) {
            try {
                moveAtomically(aside, to);
            } catch (IOException back) {
                e.addSuppressed(back);
            }
            throw e;
        }
        return aside;
    }

    /**
     * Forces a folder's entries to the device (a rename or a new file in it becomes durable).
     * Where the platform cannot open a folder for that (Windows), this does nothing.
     */
    public static void forceFolder(Path folder) throws IOException {
        try (FileChannel ch = FileChannel.open(folder, StandardOpenOption.READ)) {
            ch.force(true);
        } catch (NoSuchFileException e) {
            throw new StorageException(folder, "folder does not exist", e);
        } catch (IOException e) {
            if (System.getProperty("os.name", "").startsWith("Windows")) {
                return;
            }
            throw new StorageException(folder, "cannot force folder to the device: " + describe(e), e);
        }
    }

    /**
     * A fresh name next to {@code target}: {@code .<target name>.<kind>-<16 hex digits>}, which
     * no encoded ID can be (see {@link FolderNames}).
     */
    public static Path temporarySibling(Path target, String kind) {
        String name = target.getFileName().toString();
        String r = String.format("%016x", ThreadLocalRandom.current().nextLong());
        return target.resolveSibling("." + name + "." + kind + "-" + r);
    }

    /**
     * Deletes {@code path} and, where it is a folder, everything below it; nothing where it is
     * absent. A symbolic link is deleted itself, never followed.
     *
     * @throws StorageException naming the file or folder that could not be deleted
     */
    public static void deleteTree(Path path) throws StorageException {
        BasicFileAttributes a;
        try {
            a = Files.readAttributes(path, BasicFileAttributes.class, java.nio.file.LinkOption.NOFOLLOW_LINKS);
        } catch (NoSuchFileException e) {
            return;
        } catch (IOException e) {
            throw new StorageException(path, "cannot delete: " + describe(e), e);
        }
        if (a.isDirectory()) {
            try (DirectoryStream<Path> ds = Files.newDirectoryStream(path)) {
                for (Path p : ds) {
                    deleteTree(p);
                }
            } catch (NoSuchFileException e) {
                return;
            } catch (StorageException e) {
                throw e;
            } catch (IOException e) {
                throw new StorageException(path, "cannot delete: " + describe(e), e);
            }
        }
        try {
            Files.deleteIfExists(path);
        } catch (IOException e) {
            throw new StorageException(path, "cannot delete: " + describe(e), e);
        }
    }
}
