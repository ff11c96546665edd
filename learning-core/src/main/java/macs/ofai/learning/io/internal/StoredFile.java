package macs.ofai.learning.io.internal;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;
import java.nio.file.attribute.FileTime;
import java.util.Objects;

import macs.ofai.learning.io.StorageException;

/**
 * A stored file as it was when it was read: its path, its file key (device and inode on Unix),
 * size and modification time.
 *
 * <p>The writers of this package never change a stored file in place: every file is written new,
 * under a hidden name, and renamed into place (or into a folder that is renamed into place), which
 * gives the name a new inode and leaves the old inode's bytes as they were. So a file that still
 * has the key, size and time it had when it was read still holds the bytes that were read, and a
 * hard link to that inode keeps those bytes even after the name is later replaced — which is what
 * makes linking unchanged trajectory files into a new module folder safe (see
 * {@link TrajectoryFiles}).
 *
 * @param path     the file
 * @param key      its file key (never null)
 * @param size     its size in bytes
 * @param modified its modification time
 */
public record StoredFile(Path path, Object key, long size, FileTime modified) {

    public StoredFile {
        Objects.requireNonNull(path, "path");
        Objects.requireNonNull(key, "key");
        Objects.requireNonNull(modified, "modified");
    }

    /**
     * Returns the identity of {@code path} from its attributes {@code a}, or null where it is not
     * a regular file or its file system has no file keys (then nothing is linked).
     */
    public static StoredFile of(Path path, BasicFileAttributes a) {
        if (a == null || !a.isRegularFile() || a.fileKey() == null) {
            return null;
        }
        return new StoredFile(path, a.fileKey(), a.size(), a.lastModifiedTime());
    }

    /**
     * Returns the attributes of {@code path} itself (a symbolic link is not followed), or null
     * where nothing is there.
     *
     * @throws StorageException naming the path where they cannot be read
     */
    public static BasicFileAttributes attributes(Path path) throws StorageException {
        try {
            return Files.readAttributes(path, BasicFileAttributes.class, LinkOption.NOFOLLOW_LINKS);
        } catch (NoSuchFileException e) {
            return null;
        } catch (IOException e) {
            throw new StorageException(path, "cannot read the file's attributes: " + e, e);
        }
    }

    /** Returns whether {@code a} describes this very file, unchanged: same key, size and time. */
    public boolean sameAs(BasicFileAttributes a) {
        return a != null && a.isRegularFile() && key.equals(a.fileKey()) && size == a.size()
                && modified.equals(a.lastModifiedTime());
    }
}
