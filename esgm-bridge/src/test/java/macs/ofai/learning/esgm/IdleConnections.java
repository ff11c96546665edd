package macs.ofai.learning.esgm;

import java.io.IOException;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.util.ArrayList;
import java.util.List;

/**
 * A stranger's starvation attack (issue 28, item 2): holds {@code count} idle TCP connections to
 * each of the given ports of {@code host}, opening a new one whenever one is closed, for
 * {@code seconds}; sends nothing. Prints "holding N" once every connection was opened once, and
 * "opened N" at the end (how many connections it made in all).
 *
 * <p>{@code IdleConnections host count seconds port...}
 */
public final class IdleConnections {
    private IdleConnections() {
    }

    public static void main(String[] args) throws Exception {
        String host = args[0];
        int count = Integer.parseInt(args[1]);
        long end = System.nanoTime() + Long.parseLong(args[2]) * 1_000_000_000L;
        List<Integer> ports = new ArrayList<>();
        for (int i = 3; i < args.length; i++) {
            ports.add(Integer.parseInt(args[i]));
        }
        List<Socket> open = new ArrayList<>();
        List<Integer> of = new ArrayList<>();
        long opened = 0;
        for (int port : ports) {
            for (int i = 0; i < count; i++) {
                open.add(connect(host, port));
                of.add(port);
                opened++;
            }
        }
        System.out.println("holding " + open.size());
        System.out.flush();
        while (System.nanoTime() < end) {
            for (int i = 0; i < open.size(); i++) {
                Socket s = open.get(i);
                if (closedByPeer(s)) {
                    s.close();
                    open.set(i, connect(host, of.get(i)));
                    opened++;
                }
            }
            Thread.sleep(200);
        }
        System.out.println("opened " + opened);
        for (Socket s : open) {
            s.close();
        }
    }

    private static Socket connect(String host, int port) throws IOException {
        Socket s = new Socket();
        try {
            s.connect(new InetSocketAddress(host, port), 5000);
        } catch (IOException e) {
            // refused or timed out: kept as a closed socket, tried again in the next round
        }
        return s;
    }

    /** Whether the peer closed {@code s} (or it never connected). */
    private static boolean closedByPeer(Socket s) {
        if (!s.isConnected() || s.isClosed()) {
            return true;
        }
        try {
            s.setSoTimeout(1);
            return s.getInputStream().read() < 0;
        } catch (java.net.SocketTimeoutException e) {
            return false;
        } catch (IOException e) {
            return true;
        }
    }
}
