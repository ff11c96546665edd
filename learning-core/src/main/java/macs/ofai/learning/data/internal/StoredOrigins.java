package macs.ofai.learning.data.internal;

import macs.ofai.learning.data.GenericTrajectory;

/**
 * The stored file a {@link GenericTrajectory} was read from, kept on the trajectory for the
 * storage: a writer that finds a trajectory unchanged since it was read links its file instead of
 * writing it again. The trajectory forgets its origin as soon as its content changes (a sample
 * added, a begin or end of application moved), and a copy, slice or deserialised trajectory has
 * none. Not part of the API: this package is not exported by the module.
 */
public final class StoredOrigins {

    /** What {@link GenericTrajectory} hands over, once, when its class is initialised. */
    public interface Access {
        /** The origin recorded on {@code t}, or null. */
        Object get(GenericTrajectory<?> t);

        /** Records {@code origin} (null: none) on {@code t}. */
        void set(GenericTrajectory<?> t, Object origin);
    }

    private static volatile Access access;

    private StoredOrigins() {
    }

    /**
     * Called by GenericTrajectory's static initialiser.
     *
     * @throws IllegalStateException if an access was installed before
     */
    public static synchronized void install(Access a) {
        if (access != null) {
            throw new IllegalStateException("StoredOrigins access installed twice");
        }
        access = a;
    }

    /** Returns the origin recorded on {@code t} while its content is unchanged, or null. */
    public static Object get(GenericTrajectory<?> t) {
        ensureInstalled();
        return access.get(t);
    }

    /** Records on {@code t} the origin of its current content (null: none). */
    public static void set(GenericTrajectory<?> t, Object origin) {
        ensureInstalled();
        access.set(t, origin);
    }

    private static void ensureInstalled() {
        if (access == null) {
            // GenericTrajectory's initialiser installs the access; a caller holding a trajectory
            // has run it, so this only matters for a caller that reaches here first.
            try {
                Class.forName(GenericTrajectory.class.getName(), true, StoredOrigins.class.getClassLoader());
            } catch (ClassNotFoundException e) {
                throw new IllegalStateException(e);
            }
        }
    }
}
