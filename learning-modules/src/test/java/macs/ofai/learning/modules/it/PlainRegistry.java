package macs.ofai.learning.modules.it;

import java.rmi.registry.LocateRegistry;

/** A registry without the project's filter (a control for SerialFilterIT): args port. */
public final class PlainRegistry {
    private PlainRegistry() {
    }

    public static void main(String[] args) throws Exception {
        var r = LocateRegistry.createRegistry(Integer.parseInt(args[0]));
        System.out.println("registry running at " + args[0] + " " + r);
        Thread.sleep(Long.MAX_VALUE);
    }
}
