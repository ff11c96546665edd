package macs.ofai.learning.esgm;

import java.rmi.NoSuchObjectException;
import java.rmi.Remote;
import java.rmi.registry.Registry;
import java.rmi.server.UnicastRemoteObject;

import macs.ofai.learning.esgm.simulator.EsgmSimulator;
import macs.ofai.learning.modules.management.RmiEndpoints;

/** A loopback RMI registry on a free port with one module bound in it. */
final class RmiFixture implements AutoCloseable {
    final int port;
    final Registry registry;
    final Remote module;
    final String id;

    RmiFixture(Remote module, String id) throws Exception {
        this.port = EsgmSimulator.freePort("127.0.0.1");
        this.registry = RmiEndpoints.createRegistry(new RmiEndpoints.RegistryAddress("127.0.0.1", port));
        this.module = module;
        this.id = id;
        registry.rebind(id, RmiEndpoints.export(module, "127.0.0.1"));
    }

    /** The module's URL, //127.0.0.1:port/ID. */
    String url() {
        return "//127.0.0.1:" + port + "/" + id;
    }

    @Override
    public void close() throws Exception {
        try {
            registry.unbind(id);
        } catch (Exception ignored) {
            // already gone
        }
        try {
            UnicastRemoteObject.unexportObject(module, true);
        } catch (NoSuchObjectException ignored) {
            // not exported
        }
        UnicastRemoteObject.unexportObject(registry, true);
    }
}
