package macs.ofai.learning.modules.it;

import java.rmi.Remote;
import java.rmi.RemoteException;

/** A remote interface inside the project's packages, whose stubs a hostile client sends where none belongs. */
public interface Bait extends Remote {
    /** Never called. */
    void ping() throws RemoteException;

    /** The bait's implementation. */
    final class Impl implements Bait {
        @Override
        public void ping() {
        }
    }
}
