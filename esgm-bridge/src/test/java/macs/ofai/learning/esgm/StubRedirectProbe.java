package macs.ofai.learning.esgm;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.ObjectInputStream;
import java.io.ObjectOutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import macs.ofai.learning.modules.it.TestSets;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.modules.rmi.PartitioningModuleInterface;

/**
 * A caller that hands a loopback-only PartitioningModule a stub of the right type naming another
 * address (issue 28, item 6): the ApplicationSpacesModule's own stub with its host rewritten to
 * {@code REDIRECT} (an address of the same length this host has), and a listener there on the
 * stub's port. Prints {@code partition: ...} and {@code connection: yes|no} — whether the module
 * connected out to the address the stub named. {@code StubRedirectProbe REGISTRY_PORT REDIRECT}
 */
public final class StubRedirectProbe {
    private StubRedirectProbe() {
    }

    public static void main(String[] args) throws Exception {
        int port = Integer.parseInt(args[0]);
        String redirect = args[1];
        // this JVM's own RMI (the DGC's dirty call for the stub it reads) must not reach the listener:
        // only the module's connection counts
        RmiEndpoints.loopbackOnlyCalls();
        ApplicationSpacesModuleInterface asm = RmiEndpoints.ModuleURL.parse("//127.0.0.1:" + port
                + "/ApplicationSpacesModule").lookup(ApplicationSpacesModuleInterface.class);
        PartitioningModuleInterface pm = RmiEndpoints.ModuleURL.parse("//127.0.0.1:" + port + "/GraphPartitioner")
                .lookup(PartitioningModuleInterface.class);
        asm.addTrajectorySet("space", TestSets.of("a", 2, 50));
        asm.addTrajectorySet("space", TestSets.of("b", 2, 50));
        ByteArrayOutputStream b = new ByteArrayOutputStream();
        try (ObjectOutputStream o = new ObjectOutputStream(b)) {
            o.writeObject(asm);
        }
        byte[] bytes = b.toByteArray();
        byte[] from = "127.0.0.1".getBytes(StandardCharsets.US_ASCII);
        byte[] to = redirect.getBytes(StandardCharsets.US_ASCII);
        if (from.length != to.length) {
            throw new IllegalArgumentException(redirect + " must have as many characters as 127.0.0.1");
        }
        int found = 0;
        for (int i = 0; i + from.length <= bytes.length; i++) {
            if (java.util.Arrays.equals(bytes, i, i + from.length, from, 0, from.length)) {
                System.arraycopy(to, 0, bytes, i, to.length);
                found++;
            }
        }
        ApplicationSpacesModuleInterface redirected;
        try (ObjectInputStream in = new ObjectInputStream(new ByteArrayInputStream(bytes))) {
            redirected = (ApplicationSpacesModuleInterface) in.readObject();
        }
        Matcher m = Pattern.compile(Pattern.quote(redirect) + ":(\\d+)").matcher(redirected.toString());
        if (found == 0 || !m.find()) {
            throw new IllegalStateException("the stub names no " + redirect + ": " + redirected);
        }
        AtomicBoolean connected = new AtomicBoolean();
        try (ServerSocket listener = new ServerSocket()) {
            listener.bind(new InetSocketAddress(InetAddress.getByName(redirect), Integer.parseInt(m.group(1))));
            listener.setSoTimeout(8000);
            Thread t = new Thread(() -> {
                try (Socket s = listener.accept()) {
                    connected.set(true);
                } catch (java.io.IOException e) {
                    // nothing came
                }
            });
            t.start();
            try {
                pm.partition(redirected, "space");
                System.out.println("partition: returned");
            } catch (Exception e) {
                System.out.println("partition: refused " + e);
            }
            t.join(10_000);
        }
        System.out.println("connection: " + (connected.get() ? "yes" : "no"));
        System.exit(0);
    }
}
