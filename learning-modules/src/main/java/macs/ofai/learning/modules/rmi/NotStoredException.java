package macs.ofai.learning.modules.rmi;

import java.io.Serial;
import java.rmi.RemoteException;

/**
 * The ApplicationSpacesModule refused to hold a TrajectorySet because writing it failed (a full
 * device, a folder it may not write): the set was not added, the module is still serving, and the
 * same add may succeed once the cause is gone. A caller tells this from a lost connection by its
 * type ({@link #in}), not by its message. Over RMI it arrives wrapped in a
 * {@link java.rmi.ServerException}.
 */
public class NotStoredException extends RemoteException {
    @Serial
    private static final long serialVersionUID = 1L;

    public NotStoredException(String message, Throwable cause) {
        super(message, cause);
    }

    /** The NotStoredException {@code e} is or wraps (RMI's ServerException), or null. */
    public static NotStoredException in(RemoteException e) {
        for (Throwable t = e; t != null; t = t.getCause()) {
            if (t instanceof NotStoredException n) {
                return n;
            }
            if (t.getCause() == t) {
                break;
            }
        }
        return null;
    }
}
