package macs.ofai.learning.io.internal;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;
import java.time.LocalDateTime;
import java.time.format.DateTimeFormatter;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.applicationSpacesModule.ExistingModule;

/**
 * Writing a whole module folder so that a reader finds, at every moment, the old module or the
 * new one, whole — also when the writing process is killed at any point: the new module is built
 * complete in a hidden sibling {@code .<name>.new-<16 hex>} and made durable; then an old module is
 * renamed aside to {@code .<name>.old-<16 hex>} (to be deleted) or {@code .<name>.keep-<16 hex>}
 * (to be kept as a backup), the new one renamed into place, and the aside one deleted or renamed
 * to its dated backup name {@code <name>.backup-<yyyyMMdd-HHmmss>}. POSIX has no atomic exchange
 * of two folders, so between the two renames the name is absent: readers then read the aside
 * folder in its place ({@link #readable}), and the next writer puts it back ({@link #recover}).
 *
 * <p>{@link #recover} also removes the staging folders of a killed run. One process at a time may
 * write a given module folder (its staging siblings are taken as that writer's own).
 */
public final class ModuleSwap {
    private static final DateTimeFormatter BACKUP_TIME = DateTimeFormatter.ofPattern("yyyyMMdd-HHmmss");

    private ModuleSwap() {
    }

    /** Writes the new module complete into a new folder. */
    @FunctionalInterface
    public interface Builder {
        /**
         * Writes the module into {@code staging} (which does not exist yet; for
         * {@link Staged#finish}, it holds what {@link #stage} wrote), recording every new file and
         * folder, and every folder that got new entries, in {@code forces} (null where nothing is
         * to be forced).
         */
        void build(Path staging, Forces forces) throws IOException;
    }

    /**
     * Puts what {@code builder} writes at {@code target}, whole: see the class description.
     *
     * @param ifExists what to do with a module already at {@code target}
     * @param durable  whether to force the new module and the renames to the device
     * @return the backup the old module was kept as, or null where none was kept
     * @throws StorageException where {@code target} is a symbolic link, a file, a folder that is no
     *                          module written by this program, or a module and {@code ifExists}
     *                          is {@link ExistingModule#REFUSE} (nothing is then changed); or
     *                          naming what could not be written (the staging is then removed and
     *                          {@code target} is as it was)
     */
    public static Path replace(Path target, ExistingModule ifExists, boolean durable, Builder builder)
            throws IOException {
        // one force for everything, at finish
        try (Staged staged = stage(target, ifExists, durable, builder, false)) {
            return staged.finish(null);
        }
    }

    /**
     * The first part of {@link #replace}: checks {@code target} as it does, then writes what
     * {@code builder} writes into the hidden staging folder and, where {@code durable}, forces it;
     * {@link Staged#finish} adds the rest and puts it in place. Until then {@code target} is as it
     * was; a process killed meanwhile leaves only the staging folder, which {@link #recover}
     * removes. Which thread finishes or closes it does not matter.
     *
     * @throws StorageException as {@link #replace}; after a failure of {@code builder} the staging
     *                          is removed
     */
    public static Staged stage(Path target, ExistingModule ifExists, boolean durable, Builder builder)
            throws IOException {
        return stage(target, ifExists, durable, builder, true);
    }

    /** {@link #stage}; where not {@code forceNow}, what {@code builder} recorded is forced at finish. */
    private static Staged stage(Path target, ExistingModule ifExists, boolean durable, Builder builder,
            boolean forceNow) throws IOException {
        Path parent = target.toAbsolutePath().getParent();
        if (parent == null) {
            throw new StorageException(target, "cannot write a module at the root of a file system");
        }
        recover(target);
        boolean existing = checkTarget(target, ifExists);
        SpaceTransaction.createDurably(parent);
        Path staging = AtomicFiles.temporarySibling(target, "new");
        Forces forces;
        try {
            forces = durable ? new Forces() : null;
            builder.build(staging, forces);
            if (forces != null && forceNow) {
                forces.forceAll();
            }
        } catch (IOException | RuntimeException e) {
            AtomicFiles.deleteQuietly(staging);
            throw e;
        }
        return new Staged(target, parent, staging, ifExists, existing, forces);
    }

    /** A new module written (and forced) into its staging folder by {@link #stage}, not yet in place. */
    public static final class Staged implements AutoCloseable {
        private final Path target;
        private final Path parent;
        private final Path staging;
        private final ExistingModule ifExists;
        private final boolean existing;
        /** Null where nothing is forced; else what is to be forced at finish (empty once forced by stage). */
        private final Forces forces;
        private boolean ended;

        private Staged(Path target, Path parent, Path staging, ExistingModule ifExists, boolean existing,
                Forces forces) {
            this.target = target;
            this.parent = parent;
            this.staging = staging;
            this.ifExists = ifExists;
            this.existing = existing;
            this.forces = forces;
        }

        /**
         * Lets {@code rest} (null: nothing) add to the staging folder, which exists now; forces
         * what it records and the staging folder; then renames an old module aside and the new
         * one into place, as {@link #replace} does.
         *
         * @return the backup the old module was kept as, or null where none was kept
         * @throws StorageException naming what could not be written; the staging is then removed
         *                          and {@code target} is as it was
         * @throws IllegalStateException if it was finished or closed before
         */
        public Path finish(Builder rest) throws IOException {
            if (ended) {
                throw new IllegalStateException("the staging " + staging + " was finished or closed before");
            }
            ended = true;
            boolean durable = forces != null;
            try {
                if (rest != null) {
                    rest.build(staging, forces);
                }
                if (forces != null) {
                    forces.folder(staging);
                    forces.forceAll();
                }
            } catch (IOException | RuntimeException e) {
                AtomicFiles.deleteQuietly(staging);
                throw e;
            }
            Path aside = null;
            if (existing) {
                aside = AtomicFiles.temporarySibling(target, ifExists == ExistingModule.BACKUP ? "keep" : "old");
                try {
                    AtomicFiles.moveAtomically(target, aside);
                } catch (IOException e) {
                    AtomicFiles.deleteQuietly(staging);
                    throw e;
                }
            }
            try {
                AtomicFiles.moveAtomically(staging, target);
            } catch (IOException e) {
                if (aside != null) {
                    AtomicFiles.moveAtomically(aside, target);
                }
                AtomicFiles.deleteQuietly(staging);
                throw e;
            }
            FolderLocks.forgetPrepared(target);
            if (durable) {
                AtomicFiles.forceFolder(parent);
            }
            if (aside == null) {
                return null;
            }
            if (ifExists == ExistingModule.BACKUP) {
                Path backup = backupName(target);
                AtomicFiles.moveAtomically(aside, backup);
                if (durable) {
                    AtomicFiles.forceFolder(parent);
                }
                return backup;
            }
            AtomicFiles.deleteTree(aside);
            return null;
        }

        /** Removes the staging folder where {@link #finish} was not called; does nothing after it. */
        @Override
        public void close() {
            if (!ended) {
                ended = true;
                AtomicFiles.deleteQuietly(staging);
            }
        }
    }

    /**
     * Refuses, with the exception {@link #replace} would throw, a {@code target} that may not be
     * replaced under {@code ifExists}; changes nothing (for a check before long work).
     *
     * @throws StorageException naming {@code target} where it may not be replaced
     */
    public static void check(Path target, ExistingModule ifExists) throws StorageException {
        checkTarget(target, readable(target), ifExists);
    }

    /** Returns whether a module is at {@code target}, after refusing what may not be replaced. */
    private static boolean checkTarget(Path target, ExistingModule ifExists) throws StorageException {
        return checkTarget(target, target, ifExists);
    }

    private static boolean checkTarget(Path target, Path actual, ExistingModule ifExists) throws StorageException {
        BasicFileAttributes a = StoredFile.attributes(actual);
        if (a == null) {
            return false;
        }
        if (a.isSymbolicLink()) {
            throw new StorageException(target, "is a symbolic link: refusing to replace it (a link is never"
                    + " followed to delete what it points to); remove the link or choose another location");
        }
        if (!a.isDirectory()) {
            throw new StorageException(target, "is not a folder: refusing to replace it with an ApplicationSpacesModule");
        }
        if (!isModule(actual)) {
            throw new StorageException(target, "exists and is not an ApplicationSpacesModule written by this program"
                    + " (no " + SpaceLayout.MODULE_MARKER + " marker): refusing to replace it; move it away or"
                    + " choose another location");
        }
        if (ifExists == ExistingModule.REFUSE) {
            throw new StorageException(target, "already holds an ApplicationSpacesModule: refusing to replace it"
                    + " (move it away, or allow it to be kept as a dated backup or replaced)");
        }
        return true;
    }

    /** Returns whether {@code folder} is a module folder written by this program (it carries the marker). */
    public static boolean isModule(Path folder) throws StorageException {
        BasicFileAttributes m = StoredFile.attributes(folder.resolve(SpaceLayout.MODULE_MARKER));
        return m != null && m.isRegularFile();
    }

    /**
     * Completes or undoes what a killed writer of {@code target} left beside it: staging folders
     * are removed; a module renamed aside is put back where {@code target} is missing, and
     * otherwise deleted (or, where it was to be kept, renamed to its dated backup name).
     *
     * @throws StorageException naming what could not be put back or removed
     */
    public static void recover(Path target) throws IOException {
        Path parent = target.toAbsolutePath().getParent();
        if (parent == null || !Files.isDirectory(parent)) {
            return;
        }
        Pattern mine = siblingPattern(target);
        for (Path p : SpaceTransaction.list(parent)) {
            Matcher m = mine.matcher(p.getFileName().toString());
            if (!m.matches()) {
                continue;
            }
            switch (m.group(1)) {
                case "new" -> AtomicFiles.deleteTree(p);
                case "old" -> {
                    if (Files.exists(target, LinkOption.NOFOLLOW_LINKS)) {
                        AtomicFiles.deleteTree(p);
                    } else {
                        AtomicFiles.moveAtomically(p, target);
                    }
                }
                default -> AtomicFiles.moveAtomically(p, Files.exists(target, LinkOption.NOFOLLOW_LINKS)
                        ? backupName(target) : target);
            }
        }
    }

    /**
     * Returns the folder a reader should read for {@code target}: {@code target} itself, or where
     * it is missing because a writer was killed between renaming the old module aside and the
     * new one in, the aside one; {@code target} where there is neither.
     */
    public static Path readable(Path target) {
        if (Files.exists(target)) {
            return target;
        }
        Path parent = target.toAbsolutePath().getParent();
        if (parent == null || !Files.isDirectory(parent)) {
            return target;
        }
        try {
            Pattern mine = siblingPattern(target);
            for (Path p : SpaceTransaction.list(parent)) {
                Matcher m = mine.matcher(p.getFileName().toString());
                if (m.matches() && !m.group(1).equals("new") && Files.isDirectory(p, LinkOption.NOFOLLOW_LINKS)) {
                    return p;
                }
            }
        } catch (StorageException e) {
            return target;
        }
        return target;
    }

    /**
     * Renames {@code target} (a folder, a file or a symbolic link itself, never what a link points
     * to) to a fresh dated backup name beside it, durably, and returns that name.
     *
     * @throws StorageException naming {@code target} where it cannot be renamed
     */
    public static Path keepAsBackup(Path target) throws IOException {
        Path backup = backupName(target);
        AtomicFiles.moveAtomically(target, backup);
        FolderLocks.forgetPrepared(target);
        AtomicFiles.forceFolder(target.toAbsolutePath().getParent());
        return backup;
    }

    /** {@code .<name>.(new|old|keep)-<16 hex>} beside {@code target}. */
    private static Pattern siblingPattern(Path target) {
        return Pattern.compile("\\." + Pattern.quote(target.getFileName().toString()) + "\\.(new|old|keep)-[0-9a-f]{16}");
    }

    /** A fresh backup name beside {@code target}: {@code <name>.backup-<yyyyMMdd-HHmmss>[-n]}. */
    static Path backupName(Path target) {
        String base = target.getFileName() + ".backup-" + LocalDateTime.now().format(BACKUP_TIME);
        Path p = target.resolveSibling(base);
        for (int i = 2; Files.exists(p, LinkOption.NOFOLLOW_LINKS); i++) {
            p = target.resolveSibling(base + "-" + i);
        }
        return p;
    }
}
