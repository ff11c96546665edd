package macs.ofai.learning.io.internal;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;
import java.nio.file.attribute.FileTime;
import java.time.ZoneOffset;
import java.time.ZonedDateTime;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.UnaryOperator;

import macs.ofai.learning.data.Identifiers;
import macs.ofai.learning.io.StorageException;

/**
 * Folders of a module folder that break a rule of the layout: a name that is not the canonical
 * encoding of a valid ID, or an ID that another folder of the same container already holds up to
 * case or Unicode normalisation (the two would be one folder on a case-insensitive file system).
 * The program never stores such a folder (an add that would is refused before anything is
 * written); one can come from an earlier version, a copy between file systems, or a hand.
 *
 * <p>Readers pass over a stray folder with a warning naming it (the oldest of twins is the one
 * read), so that such a folder never makes a store unreadable; the first write of a process to a
 * module folder moves the strays out of the layout into {@code <module>.quarantine/<UTC time>/}
 * beside it, keeping their relative paths (nothing is deleted).
 */
public final class StrayFolders {
    private static final System.Logger LOG = System.getLogger(StrayFolders.class.getName());
    private static final DateTimeFormatter STAMP = DateTimeFormatter.ofPattern("yyyyMMdd-HHmmss-SSS");

    private StrayFolders() {
    }

    /** A stray folder and the rule it breaks. */
    public record Stray(Path folder, String reason) {
    }

    /**
     * The strays among {@code names} (folder names of one container, in {@code parent}), by name:
     * those {@code decode} refuses (it throws {@link IllegalArgumentException}), and of folders
     * whose IDs share a fold key all but the oldest (by last modification, then name).
     */
    public static Map<String, Stray> among(Path parent, List<String> names, UnaryOperator<String> decode, String kind) {
        Map<String, Stray> out = new LinkedHashMap<>();
        Map<String, List<String>> byKey = new HashMap<>();
        Map<String, String> ids = new HashMap<>();
        for (String name : names) {
            String id;
            try {
                id = decode.apply(name);
            } catch (IllegalArgumentException e) {
                out.put(name, new Stray(parent.resolve(name), "its name is not the encoding of a valid " + kind
                        + " ID (" + e.getMessage() + ")"));
                continue;
            }
            ids.put(name, id);
            byKey.computeIfAbsent(Identifiers.foldKey(id), k -> new ArrayList<>()).add(name);
        }
        for (List<String> twins : byKey.values()) {
            if (twins.size() < 2) {
                continue;
            }
            twins.sort(Comparator.comparing((String n) -> modified(parent.resolve(n))).thenComparing(n -> n));
            String kept = twins.get(0);
            for (String n : twins.subList(1, twins.size())) {
                out.put(n, new Stray(parent.resolve(n), kind + " '" + Identifiers.printable(ids.get(n)) + "' differs from '"
                        + Identifiers.printable(ids.get(kept)) + "' (folder " + kept + ", older) only in case or Unicode"
                        + " normalisation: the two would be one folder on a case-insensitive file system"));
            }
        }
        return out;
    }

    private static FileTime modified(Path p) {
        try {
            return Files.readAttributes(p, BasicFileAttributes.class, LinkOption.NOFOLLOW_LINKS).lastModifiedTime();
        } catch (IOException e) {
            return FileTime.fromMillis(Long.MAX_VALUE);
        }
    }

    /** Logs that a reader passes over {@code stray}. */
    public static void passOver(Stray stray) {
        LOG.log(System.Logger.Level.WARNING, "passing over the stray folder " + stray.folder() + ": "
                + stray.reason() + " (the next write to the module moves it to the module's .quarantine folder)");
    }

    /**
     * Every stray of the module folder {@code module}: its space folders, and the set folders of
     * each space that is not a stray itself.
     *
     * @throws StorageException naming a folder that cannot be listed
     */
    public static List<Stray> inModule(Path module) throws StorageException {
        List<Stray> out = new ArrayList<>();
        if (!Files.isDirectory(module, LinkOption.NOFOLLOW_LINKS)) {
            return out;
        }
        List<String> spaces = new ArrayList<>();
        for (Path p : SpaceTransaction.list(module)) {
            String name = p.getFileName().toString();
            if (!FolderNames.isInternal(name) && Files.isDirectory(p, LinkOption.NOFOLLOW_LINKS)) {
                spaces.add(name);
            }
        }
        spaces.sort(null);
        Map<String, Stray> straySpaces = among(module, spaces, FolderNames::decode, "ApplicationSpace");
        out.addAll(straySpaces.values());
        for (String s : spaces) {
            if (!straySpaces.containsKey(s)) {
                Path space = module.resolve(s);
                out.addAll(among(space, setFolderNames(space), SpaceLayout::setID, "TrajectorySet").values());
            }
        }
        return out;
    }

    /** The names of the set folders of {@code space} (neither reserved nor hidden), sorted. */
    public static List<String> setFolderNames(Path space) throws StorageException {
        List<String> out = new ArrayList<>();
        for (Path p : SpaceTransaction.list(space)) {
            String name = p.getFileName().toString();
            if (!SpaceLayout.isReserved(name) && !FolderNames.isInternal(name)
                    && Files.isDirectory(p, LinkOption.NOFOLLOW_LINKS)) {
                out.add(name);
            }
        }
        out.sort(null);
        return out;
    }

    /**
     * Moves every stray of {@code module} to {@code <module>.quarantine/<UTC time>/<its path in
     * the module>}, durably, with a warning naming each; returns the quarantine folder, or null
     * where there was none. For the first write of a process to the folder (which holds it).
     *
     * @throws StorageException naming what could not be moved
     */
    public static Path quarantine(Path module) throws IOException {
        List<Stray> strays = inModule(module);
        if (strays.isEmpty()) {
            return null;
        }
        Path abs = module.toAbsolutePath().normalize();
        Path root = abs.resolveSibling(abs.getFileName() + ".quarantine")
                .resolve(ZonedDateTime.now(ZoneOffset.UTC).format(STAMP));
        for (Stray s : strays) {
            Path rel = abs.relativize(s.folder().toAbsolutePath().normalize());
            Path to = root.resolve(rel.toString());
            try {
                Files.createDirectories(to.getParent());
                AtomicFiles.moveAtomically(s.folder(), to);
                AtomicFiles.forceFolder(to.getParent());
                AtomicFiles.forceFolder(s.folder().toAbsolutePath().getParent());
            } catch (IOException e) {
                throw new StorageException(s.folder(), "cannot move this stray folder (" + s.reason() + ") to "
                        + to + ": " + AtomicFiles.describe(e), e);
            }
            LOG.log(System.Logger.Level.WARNING, "moved the stray folder " + s.folder() + " to " + to + ": "
                    + s.reason());
        }
        return root;
    }
}
