package macs.ofai.learning.modules.rmi;

import java.rmi.RemoteException;
import java.util.Set;

/**
 * A module that transfers what the learning derived into the representations needed by the
 * components that store or use it, here the Affordance Representation Repository (spec 3.1, 4.2).
 */
public interface DataSupplyControlModule extends ControlModule {

    /** Checks now; @return the IDs of the spaces whose affordances were transferred by this check. */
    Set<String> checkNow() throws RemoteException;
}
