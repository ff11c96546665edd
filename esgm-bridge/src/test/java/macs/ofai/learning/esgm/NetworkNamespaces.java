package macs.ofai.learning.esgm;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ThreadLocalRandom;
import java.util.concurrent.TimeUnit;

/**
 * Several hosts on one machine (recipes/netns-hosts.md): one Linux network namespace per host,
 * each joined by a veth pair to a bridge in a namespace of its own, each with its own address in a
 * /24 that, like the names, is new for every run. {@link #close()} kills what was started in them
 * and deletes every namespace (which removes the veth pairs and the bridge), also after a failure.
 * Needs root and iproute2.
 */
final class NetworkNamespaces implements AutoCloseable {

    /** One host: its namespace and address. */
    record Host(String name, String namespace, String address) {
    }

    private final String tag;
    private final String lan;
    private final Map<String, Host> hosts = new LinkedHashMap<>();
    private final List<JavaProcess> started = new ArrayList<>();
    private final List<String> namespaces = new ArrayList<>();

    /**
     * Whether this machine can make network namespaces (root and {@code ip netns}), or why not.
     *
     * @return null where it can, else the reason
     */
    static String unavailable() {
        if (!"root".equals(System.getProperty("user.name"))) {
            return "network namespaces need root (user is " + System.getProperty("user.name") + ")";
        }
        if (ExternalTools.onPath("ip") == null && !java.nio.file.Files.isExecutable(Path.of("/usr/sbin/ip"))
                && !java.nio.file.Files.isExecutable(Path.of("/sbin/ip"))) {
            return "the ip command is missing";
        }
        try {
            Process p = new ProcessBuilder(ip(), "netns", "list").redirectErrorStream(true).start();
            String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
            if (!p.waitFor(20, TimeUnit.SECONDS) || p.exitValue() != 0) {
                return "ip netns does not work here: " + out.strip();
            }
        } catch (IOException | InterruptedException e) {
            return "ip netns cannot be run: " + e;
        }
        return null;
    }

    private static String ip() {
        for (String c : new String[] {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip"}) {
            if (java.nio.file.Files.isExecutable(Path.of(c))) {
                return c;
            }
        }
        return "ip";
    }

    /** Makes a namespace per name in {@code names}, all on one bridge, addresses .2, .3, … of a new /24. */
    NetworkNamespaces(String... names) throws IOException, InterruptedException {
        this(null, List.of(names));
    }

    /** As {@link #NetworkNamespaces(String...)}, on the /24 {@code subnetPrefix} ("10.0.0."). */
    static NetworkNamespaces onSubnet(String subnetPrefix, String... names) throws IOException, InterruptedException {
        return new NetworkNamespaces(subnetPrefix, List.of(names));
    }

    /**
     * Makes a namespace per name in {@code names}, all on one bridge, addresses .2, .3, … of the
     * /24 {@code subnet} ("10.0.0."; null: a new one). The namespaces are joined to nothing else, so
     * a fixed subnet (one a document names) meets no network of the machine's.
     */
    private NetworkNamespaces(String subnetPrefix, List<String> names) throws IOException, InterruptedException {
        long pid = ProcessHandle.current().pid();
        ThreadLocalRandom r = ThreadLocalRandom.current();
        tag = Long.toString(pid % 1296, 36) + Integer.toString(r.nextInt(1296), 36);
        String subnet = subnetPrefix != null ? subnetPrefix : "10." + (100 + pid % 100) + "." + r.nextInt(256) + ".";
        lan = "macs-" + tag + "-lan";
        try {
            add(lan);
            run(ip(), "-n", lan, "link", "add", "br0", "type", "bridge");
            run(ip(), "-n", lan, "link", "set", "br0", "up");
            int i = 0;
            for (String name : names) {
                String ns = "macs-" + tag + "-" + name;
                add(ns);
                String here = "v" + tag + i + "h";
                String there = "v" + tag + i + "b";
                run(ip(), "link", "add", here, "type", "veth", "peer", "name", there);
                run(ip(), "link", "set", there, "netns", lan);
                run(ip(), "-n", lan, "link", "set", there, "master", "br0");
                run(ip(), "-n", lan, "link", "set", there, "up");
                run(ip(), "link", "set", here, "netns", ns);
                String address = subnet + (2 + i);
                run(ip(), "-n", ns, "addr", "add", address + "/24", "dev", here);
                run(ip(), "-n", ns, "link", "set", here, "up");
                run(ip(), "-n", ns, "link", "set", "lo", "up");
                hosts.put(name, new Host(name, ns, address));
                i++;
            }
        } catch (IOException | InterruptedException | RuntimeException e) {
            close();
            throw e;
        }
    }

    private void add(String ns) throws IOException, InterruptedException {
        run(ip(), "netns", "add", ns);
        namespaces.add(ns);
    }

    /** The host of {@code name}. */
    Host host(String name) {
        Host h = hosts.get(name);
        if (h == null) {
            throw new IllegalArgumentException("no host " + name + " (" + hosts.keySet() + ")");
        }
        return h;
    }

    /** Runs a command to its end (at most 60 s); @return its output. @throws IOException if it fails */
    static String run(String... cmd) throws IOException, InterruptedException {
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
        p.getOutputStream().close();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        if (!p.waitFor(60, TimeUnit.SECONDS)) {
            p.destroyForcibly();
            throw new IOException(String.join(" ", cmd) + ": did not end");
        }
        if (p.exitValue() != 0) {
            throw new IOException(String.join(" ", cmd) + ": status " + p.exitValue() + ": " + out.strip());
        }
        return out;
    }

    /** The command prefix that runs a program in {@code host}'s namespace. */
    List<String> in(String host) {
        return List.of(ip(), "netns", "exec", host(host).namespace());
    }

    /**
     * Starts a JVM with the test's class path in {@code host}'s namespace, its RMI host name that
     * host's address; remembered, so that {@link #close()} kills it.
     */
    JavaProcess java(String host, String name, Path dir, List<String> jvmArgs, String mainClass, String... args)
            throws IOException {
        List<String> opts = new ArrayList<>(List.of("-Djava.rmi.server.hostname=" + host(host).address()));
        opts.addAll(jvmArgs);
        JavaProcess p = new JavaProcess(host + "/" + name, dir, in(host), opts, mainClass, args);
        synchronized (started) {
            started.add(p);
        }
        return p;
    }

    /** Kills every JVM started here, then deletes the namespaces (and with them the links). */
    @Override
    public void close() {
        synchronized (started) {
            for (JavaProcess p : started) {
                p.close();
            }
        }
        for (String ns : namespaces.reversed()) {
            try {
                run(ip(), "netns", "del", ns);
            } catch (IOException | InterruptedException e) {
                System.err.println("NetworkNamespaces: could not delete " + ns + ": " + e.getMessage());
            }
        }
    }

    @Override
    public String toString() {
        return "NetworkNamespaces[" + tag + ": " + hosts.values() + "]";
    }
}
