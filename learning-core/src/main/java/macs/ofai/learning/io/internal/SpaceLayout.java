package macs.ofai.learning.io.internal;

import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import macs.ofai.learning.io.channelExtractor.ChannelExtractorStorage;
import macs.ofai.learning.io.eventCharacteriser.EventCharacteriserStorage;
import macs.ofai.learning.io.partitioner.PartitionerStorage;
import macs.ofai.learning.io.trajectory.GenericTrajectoryXMLFileWriter;

/**
 * The names inside an ApplicationSpace folder (see the package description): set folders, the
 * reserved folders of derived objects, object files, and the writers' hidden working names.
 */
public final class SpaceLayout {
    /** Folder of the Partitioners. */
    public static final String PARTITIONERS = PartitionerStorage.FOLDER;
    /** Folder of the ChannelExtractors. */
    public static final String CHANNEL_EXTRACTORS = ChannelExtractorStorage.FOLDER;
    /** Folder of the EventCharacterisers. */
    public static final String EVENT_CHARACTERISERS = EventCharacteriserStorage.FOLDER;
    /** The reserved folder names, which no TrajectorySet folder can have. */
    public static final Set<String> RESERVED = Set.of(PARTITIONERS, CHANNEL_EXTRACTORS, EVENT_CHARACTERISERS);
    /** The file of a trajectory in its folder. */
    public static final String TRAJECTORY_FILE = GenericTrajectoryXMLFileWriter.FILE_NAME;
    /**
     * The marker file a module folder written by this program carries ("this folder is an
     * ApplicationSpacesModule; the writers may mirror into it").
     */
    public static final String MODULE_MARKER = ".ApplicationSpacesModule";
    /** The extension of derived-object files. */
    public static final String OBJECT_EXTENSION = ".xml";

    /** A set folder renamed aside while being replaced: {@code .<set folder>.old-<16 hex>}. */
    private static final Pattern ASIDE = Pattern.compile("\\.(.+)\\.old-[0-9a-f]{16}");

    private SpaceLayout() {
    }

    /**
     * The folder name of a TrajectorySet: its ID encoded, a reserved name's first letter encoded.
     *
     * @throws IllegalArgumentException if the ID has no folder name (too long, unpaired surrogate)
     */
    public static String setFolder(String setID) {
        return FolderNames.encode(setID, RESERVED);
    }

    /**
     * The ID of the TrajectorySet in folder {@code name} (the inverse of {@link #setFolder}).
     *
     * @throws IllegalArgumentException if the name is not the canonical encoding of a valid ID
     */
    public static String setID(String folderName) {
        return FolderNames.decode(folderName, RESERVED);
    }

    /** The folder name of a trajectory. */
    public static String trajectoryFolder(String trajectoryID) {
        return FolderNames.encode(trajectoryID);
    }

    /** The folder name of an ApplicationSpace in a module folder. */
    public static String spaceFolder(String spaceID) {
        return FolderNames.encode(spaceID);
    }

    /** The file name of a derived object stored under {@code name}. */
    public static String objectFile(String name) {
        return FolderNames.encode(name) + OBJECT_EXTENSION;
    }

    /**
     * The name of the derived object in file {@code fileName}, or null where it is not an object
     * file (hidden, or not ending in {@code .xml}).
     *
     * @throws IllegalArgumentException if the name is not a valid encoding
     */
    public static String objectName(String fileName) {
        if (FolderNames.isInternal(fileName) || !fileName.endsWith(OBJECT_EXTENSION)
                || fileName.length() == OBJECT_EXTENSION.length()) {
            return null;
        }
        return FolderNames.decode(fileName.substring(0, fileName.length() - OBJECT_EXTENSION.length()));
    }

    /** Whether {@code folderName} is one of the reserved folders of derived objects. */
    public static boolean isReserved(String folderName) {
        return RESERVED.contains(folderName);
    }

    /**
     * The set folder that {@code name} was renamed aside from while being replaced, or null where
     * {@code name} is no such folder.
     */
    public static String asideTarget(String name) {
        Matcher m = ASIDE.matcher(name);
        return m.matches() ? m.group(1) : null;
    }
}
