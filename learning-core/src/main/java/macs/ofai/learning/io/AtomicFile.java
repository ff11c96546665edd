package macs.ofai.learning.io;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFileAttributeView;
import java.nio.file.attribute.PosixFilePermissions;

import macs.ofai.learning.io.internal.AtomicFiles;

/**
 * Files and folders that appear whole or not at all, for every part of the project that writes
 * something a user keeps (a state file, a README table, a certificate list, a picture, a
 * recording): the content goes to a hidden temporary file beside the target, is forced to the
 * device, and is renamed over the target in one atomic step, the folder forced after it (DESIGN
 * 3). On any failure the temporary is removed and the target is as it was; the error
 * ({@link StorageException}) names the target. The one implementation is the storage's own; this
 * is its public face.
 */
public final class AtomicFile {
    private AtomicFile() {
    }

    /** Writes a file's content to a stream; may throw I/O errors. */
    @FunctionalInterface
    public interface Content {
        void writeTo(OutputStream out) throws IOException;
    }

    /** Replaces {@code target} by what {@code content} writes (see the class comment). */
    public static void write(Path target, Content content) throws IOException {
        AtomicFiles.write(target, content::writeTo);
    }

    /** Replaces {@code target} by {@code text} in UTF-8. */
    public static void writeString(Path target, String text) throws IOException {
        byte[] bytes = text.getBytes(StandardCharsets.UTF_8);
        write(target, out -> out.write(bytes));
    }

    /**
     * Replaces {@code target} by {@code text} in UTF-8, the file of mode {@code mode} ("rw-r--r--")
     * before it takes the target's place, whatever the umask (where the file system has modes).
     */
    public static void writeString(Path target, String text, String mode) throws IOException {
        byte[] bytes = text.getBytes(StandardCharsets.UTF_8);
        Path tmp = AtomicFiles.writeTemporary(target, out -> out.write(bytes), true);
        try {
            if (Files.getFileAttributeView(tmp, PosixFileAttributeView.class) != null) {
                Files.setPosixFilePermissions(tmp, PosixFilePermissions.fromString(mode));
            }
        } catch (IOException | IllegalArgumentException e) {
            AtomicFiles.deleteQuietly(tmp);
            throw e;
        }
        AtomicFiles.commit(tmp, target, true);
    }

    /**
     * Renames {@code from} (a file, folder or link made beside it) over {@code target} atomically,
     * replacing a file or link there, and forces the folder.
     */
    public static void replace(Path from, Path target) throws IOException {
        AtomicFiles.commit(from, target, true);
    }

    /** Renames the folder (or file) {@code from} to {@code to} atomically; {@code to} must not exist, or be an empty folder. */
    public static void move(Path from, Path to) throws IOException {
        AtomicFiles.moveAtomically(from, to);
    }
}
