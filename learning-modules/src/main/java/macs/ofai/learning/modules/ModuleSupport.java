package macs.ofai.learning.modules;

import java.rmi.RemoteException;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.tools.ParameterProvider;

/** What the learning modules share: their ID and fetching a space. */
final class ModuleSupport {

    private ModuleSupport() {
    }

    /** The module's ID: the LAModule ID, or {@code fallback} where the provider has none. */
    static String moduleID(ParameterProvider p, String fallback) {
        String id = p.getModuleID();
        return id == null || id.isBlank() ? fallback : id;
    }

    /**
     * A module's copies of the spaces it learns on ({@link SpaceReplica}), one per serving module
     * and space: each learning round fetches the sets added since the last one and the derived
     * objects, not the whole space.
     */
    static final class Replicas {
        /** A copy's key: the serving module (stubs of one remote object are equal) and the space. */
        private record Key(ApplicationSpacesModuleInterface module, String spaceID) {
        }

        private final java.util.Map<Key, SpaceReplica> copies = new java.util.concurrent.ConcurrentHashMap<>();

        /**
         * The space {@code spaceID} from {@code appModule}, as it is now, with its derived objects
         * where {@code derived} (the partitioning needs the sets only).
         *
         * @throws IllegalArgumentException if there is none
         */
        ApplicationSpace space(ApplicationSpacesModuleInterface appModule, String spaceID, boolean derived)
                throws RemoteException {
            if (appModule == null) {
                throw new IllegalArgumentException("no ApplicationSpacesModuleInterface given");
            }
            SpaceReplica r = copies.computeIfAbsent(new Key(appModule, spaceID), k -> new SpaceReplica(spaceID));
            synchronized (r) {
                return r.refresh(appModule, derived);
            }
        }

        /** The space with its derived objects. */
        ApplicationSpace space(ApplicationSpacesModuleInterface appModule, String spaceID) throws RemoteException {
            return space(appModule, spaceID, true);
        }
    }

    /**
     * The name of the Partitioner of {@code space} to use: {@code configured} where given, else the
     * only one the space holds.
     *
     * @throws IllegalArgumentException if there is none, or several and none configured, or the
     *         configured one is missing
     */
    static String partitionerName(ApplicationSpace space, String configured) {
        if (configured != null) {
            if (space.getPartitioner(configured) == null) {
                throw new IllegalArgumentException("ApplicationSpace '" + space.getID() + "' has no Partitioner '"
                        + configured + "' (it has " + space.getPartitioners().keySet() + ")");
            }
            return configured;
        }
        var names = space.getPartitioners().keySet();
        if (names.size() != 1) {
            throw new IllegalArgumentException("ApplicationSpace '" + space.getID() + "' has "
                    + (names.isEmpty() ? "no Partitioner: partition it first"
                            : "several Partitioners " + names + ": say which with parameter Partitioner"));
        }
        return names.iterator().next();
    }
}
